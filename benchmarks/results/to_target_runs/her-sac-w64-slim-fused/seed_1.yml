task: position
algo: sac
arm: her-sac-w64-slim-fused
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
steps: 12500
wall_s: 86.7
to_target:
  steps: 12500
  wall_s: 86.7
evaluations:
- steps: 1250
  wall_s: 2.9
  success_rate: 0.0
  median_error_m: 0.11655555648637317
  eval_wall_s: 5.7
  load_avg_1min: 1.98
- steps: 2500
  wall_s: 11.9
  success_rate: 0.0
  median_error_m: 0.05092371108370928
  eval_wall_s: 5.8
  load_avg_1min: 1.99
- steps: 3750
  wall_s: 21.7
  success_rate: 0.0
  median_error_m: 0.016067563448693624
  eval_wall_s: 5.9
  load_avg_1min: 1.99
- steps: 5000
  wall_s: 31.6
  success_rate: 0.1
  median_error_m: 0.00976955764276527
  eval_wall_s: 5.2
  load_avg_1min: 1.99
- steps: 6250
  wall_s: 41.1
  success_rate: 0.5
  median_error_m: 0.005180821576124762
  eval_wall_s: 3.1
  load_avg_1min: 2.0
- steps: 7500
  wall_s: 50.2
  success_rate: 0.85
  median_error_m: 0.003709342291325311
  eval_wall_s: 1.2
  load_avg_1min: 2.0
- steps: 8750
  wall_s: 59.6
  success_rate: 0.75
  median_error_m: 0.004501969487609789
  eval_wall_s: 1.7
  load_avg_1min: 2.0
- steps: 10000
  wall_s: 68.7
  success_rate: 0.85
  median_error_m: 0.0032863738504317576
  eval_wall_s: 1.1
  load_avg_1min: 2.0
- steps: 11250
  wall_s: 77.7
  success_rate: 0.9
  median_error_m: 0.0028612910421585563
  eval_wall_s: 0.9
  load_avg_1min: 2.0
- steps: 12500
  wall_s: 86.7
  success_rate: 0.95
  median_error_m: 0.00194773914043893
  eval_wall_s: 0.6
  load_avg_1min: 2.0
steps_per_s: 144.2
held_out:
  success_rate: 0.9
  median_error_m: 0.0013303955773144448
