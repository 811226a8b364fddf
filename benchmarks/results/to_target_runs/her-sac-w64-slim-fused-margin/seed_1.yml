task: position
algo: sac
arm: her-sac-w64-slim-fused-margin
seed: 1
conf_file: zoo_configs/recipes/her/sac.yml
hyper_overrides:
  replay_buffer_class: tasks.policies.her_buffer.SlimHerReplayBuffer
  policy_kwargs: dict(net_arch=[64, 64], optimizer_kwargs=dict(fused=True))
env_overrides: {}
protocol: 2
eval_every: 1250
target: success >= 95% and median final distance <= 2 mm on check seeds 3000-3019,
  then scored on held-out seeds 1000-1019
steps: 15000
wall_s: 106.5
to_target:
  steps: 15000
  wall_s: 106.5
evaluations:
- steps: 1250
  wall_s: 2.8
  success_rate: 0.0
  median_error_m: 0.11655555648637317
  eval_wall_s: 6.0
  load_avg_1min: 2.01
- steps: 2500
  wall_s: 12.9
  success_rate: 0.0
  median_error_m: 0.05092371108370928
  eval_wall_s: 6.3
  load_avg_1min: 2.01
- steps: 3750
  wall_s: 22.0
  success_rate: 0.0
  median_error_m: 0.016067563448693624
  eval_wall_s: 5.7
  load_avg_1min: 2.01
- steps: 5000
  wall_s: 31.5
  success_rate: 0.1
  median_error_m: 0.00976955764276527
  eval_wall_s: 5.2
  load_avg_1min: 2.0
- steps: 6250
  wall_s: 40.8
  success_rate: 0.5
  median_error_m: 0.005180821576124762
  eval_wall_s: 3.0
  load_avg_1min: 2.08
- steps: 7500
  wall_s: 50.3
  success_rate: 0.85
  median_error_m: 0.003709342291325311
  eval_wall_s: 1.2
  load_avg_1min: 2.07
- steps: 8750
  wall_s: 59.6
  success_rate: 0.75
  median_error_m: 0.004501969487609789
  eval_wall_s: 1.6
  load_avg_1min: 2.06
- steps: 10000
  wall_s: 69.1
  success_rate: 0.85
  median_error_m: 0.0032863738504317576
  eval_wall_s: 1.2
  load_avg_1min: 2.05
- steps: 11250
  wall_s: 78.4
  success_rate: 0.9
  median_error_m: 0.0028612910421585563
  eval_wall_s: 0.9
  load_avg_1min: 2.04
- steps: 12500
  wall_s: 87.7
  success_rate: 0.95
  median_error_m: 0.00194773914043893
  eval_wall_s: 0.6
  load_avg_1min: 2.03
- steps: 13750
  wall_s: 97.0
  success_rate: 0.95
  median_error_m: 0.0015943356659772043
  eval_wall_s: 0.6
  load_avg_1min: 2.03
- steps: 15000
  wall_s: 106.5
  success_rate: 1.0
  median_error_m: 0.0010278277719248643
  eval_wall_s: 0.3
  load_avg_1min: 2.02
check_target:
- 1.0
- 0.0015
steps_per_s: 140.9
held_out:
  success_rate: 1.0
  median_error_m: 0.0011894529865028936
