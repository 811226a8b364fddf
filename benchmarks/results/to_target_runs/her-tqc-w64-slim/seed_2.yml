task: position
algo: tqc
arm: her-tqc-w64-slim
seed: 2
conf_file: zoo_configs/recipes/her/sac.yml
hyper_overrides:
  policy_kwargs: dict(net_arch=[64, 64])
  replay_buffer_class: tasks.policies.her_buffer.SlimHerReplayBuffer
env_overrides: {}
protocol: 2
eval_every: 2500
target: success >= 95% and median final distance <= 2 mm on check seeds 3000-3019,
  then scored on held-out seeds 1000-1019
steps: 20000
wall_s: 437.0
to_target:
  steps: 20000
  wall_s: 437.0
evaluations:
- steps: 2500
  wall_s: 38.4
  success_rate: 0.0
  median_error_m: 0.11191822995317224
  eval_wall_s: 9.2
  load_avg_1min: 2.12
- steps: 5000
  wall_s: 100.0
  success_rate: 0.0
  median_error_m: 0.02910718310082941
  eval_wall_s: 7.1
  load_avg_1min: 2.03
- steps: 7500
  wall_s: 159.9
  success_rate: 0.35
  median_error_m: 0.00714748499364109
  eval_wall_s: 4.5
  load_avg_1min: 2.08
- steps: 10000
  wall_s: 220.1
  success_rate: 0.85
  median_error_m: 0.00282740582039293
  eval_wall_s: 1.3
  load_avg_1min: 1.91
- steps: 12500
  wall_s: 274.4
  success_rate: 0.9
  median_error_m: 0.00302447230010012
  eval_wall_s: 1.3
  load_avg_1min: 1.55
- steps: 15000
  wall_s: 327.6
  success_rate: 0.65
  median_error_m: 0.004156138747663454
  eval_wall_s: 2.6
  load_avg_1min: 1.89
- steps: 17500
  wall_s: 380.6
  success_rate: 0.95
  median_error_m: 0.0021361758827048317
  eval_wall_s: 0.8
  load_avg_1min: 1.96
- steps: 20000
  wall_s: 437.0
  success_rate: 0.95
  median_error_m: 0.0018847024846148463
  eval_wall_s: 0.7
  load_avg_1min: 1.98
steps_per_s: 45.8
held_out:
  success_rate: 0.95
  median_error_m: 0.002135795138321621
