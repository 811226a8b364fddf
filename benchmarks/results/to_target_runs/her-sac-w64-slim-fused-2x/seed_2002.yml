task: position
algo: sac
arm: her-sac-w64-slim-fused-2x
seed: 2002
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
wall_s: 104.0
to_target:
  steps: 15000
  wall_s: 104.0
evaluations:
- steps: 1250
  wall_s: 3.0
  success_rate: 0.0
  median_error_m: 0.09660619468935508
  eval_wall_s: 6.1
  load_avg_1min: 2.07
- steps: 2500
  wall_s: 12.0
  success_rate: 0.0
  median_error_m: 0.09240052517624517
  eval_wall_s: 6.0
  load_avg_1min: 2.06
- steps: 3750
  wall_s: 21.2
  success_rate: 0.05
  median_error_m: 0.06143263342879131
  eval_wall_s: 5.4
  load_avg_1min: 2.04
- steps: 5000
  wall_s: 30.2
  success_rate: 0.05
  median_error_m: 0.03431788676902283
  eval_wall_s: 5.5
  load_avg_1min: 2.03
- steps: 6250
  wall_s: 39.3
  success_rate: 0.05
  median_error_m: 0.018457258125794625
  eval_wall_s: 5.4
  load_avg_1min: 2.02
- steps: 7500
  wall_s: 48.3
  success_rate: 0.2
  median_error_m: 0.011618356347921775
  eval_wall_s: 4.6
  load_avg_1min: 2.02
- steps: 8750
  wall_s: 57.5
  success_rate: 1.0
  median_error_m: 0.002891889209674512
  eval_wall_s: 0.3
  load_avg_1min: 2.02
- steps: 10000
  wall_s: 67.0
  success_rate: 0.85
  median_error_m: 0.0029899753301262312
  eval_wall_s: 1.1
  load_avg_1min: 2.01
- steps: 11250
  wall_s: 76.3
  success_rate: 1.0
  median_error_m: 0.002344207686880863
  eval_wall_s: 0.3
  load_avg_1min: 2.01
- steps: 12500
  wall_s: 85.4
  success_rate: 1.0
  median_error_m: 0.0020688076837557597
  eval_wall_s: 0.3
  load_avg_1min: 2.01
- steps: 13750
  wall_s: 94.6
  success_rate: 1.0
  median_error_m: 0.0016335371501091079
  eval_wall_s: 0.3
  load_avg_1min: 2.01
- steps: 15000
  wall_s: 104.0
  success_rate: 1.0
  median_error_m: 0.0013280986100057469
  eval_wall_s: 0.3
  load_avg_1min: 2.0
confirm: 2
steps_per_s: 144.2
held_out:
  success_rate: 1.0
  median_error_m: 0.0012865069530739943
