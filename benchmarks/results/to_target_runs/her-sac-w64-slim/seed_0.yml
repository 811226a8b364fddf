task: position
algo: sac
arm: her-sac-w64-slim
seed: 0
conf_file: zoo_configs/recipes/her/sac.yml
hyper_overrides:
  policy_kwargs: dict(net_arch=[64, 64])
  replay_buffer_class: tasks.policies.her_buffer.SlimHerReplayBuffer
env_overrides: {}
protocol: 2
target: success >= 95% and median final distance <= 2 mm on check seeds 3000-3019,
  then scored on held-out seeds 1000-1019
steps: 20000
wall_s: 263.2
to_target:
  steps: 20000
  wall_s: 263.2
evaluations:
- steps: 2500
  wall_s: 22.2
  success_rate: 0.0
  median_error_m: 0.06563447710160973
  eval_wall_s: 11.5
  load_avg_1min: 1.8
- steps: 5000
  wall_s: 73.9
  success_rate: 0.0
  median_error_m: 0.015889449204437533
  eval_wall_s: 8.9
  load_avg_1min: 2.34
- steps: 7500
  wall_s: 107.7
  success_rate: 0.7
  median_error_m: 0.003570731206627365
  eval_wall_s: 2.4
  load_avg_1min: 2.17
- steps: 10000
  wall_s: 137.6
  success_rate: 0.8
  median_error_m: 0.004097089505828237
  eval_wall_s: 1.6
  load_avg_1min: 2.16
- steps: 12500
  wall_s: 166.7
  success_rate: 0.95
  median_error_m: 0.0027352064490002515
  eval_wall_s: 0.7
  load_avg_1min: 2.1
- steps: 15000
  wall_s: 196.8
  success_rate: 1.0
  median_error_m: 0.002261589443449328
  eval_wall_s: 0.6
  load_avg_1min: 2.06
- steps: 17500
  wall_s: 229.0
  success_rate: 1.0
  median_error_m: 0.002681486065091353
  eval_wall_s: 0.4
  load_avg_1min: 2.03
- steps: 20000
  wall_s: 263.2
  success_rate: 1.0
  median_error_m: 0.0009572343622989124
  eval_wall_s: 0.3
  load_avg_1min: 2.02
steps_per_s: 76.0
held_out:
  success_rate: 1.0
  median_error_m: 0.0010260300821352186
