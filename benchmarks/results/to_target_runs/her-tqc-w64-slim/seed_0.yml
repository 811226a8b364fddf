task: position
algo: tqc
arm: her-tqc-w64-slim
seed: 0
conf_file: zoo_configs/recipes/her/sac.yml
hyper_overrides:
  policy_kwargs: dict(net_arch=[64, 64])
  replay_buffer_class: tasks.policies.her_buffer.SlimHerReplayBuffer
env_overrides: {}
protocol: 2
eval_every: 2500
target: success >= 95% and median final distance <= 2 mm on check seeds 3000-3019,
  then scored on held-out seeds 1000-1019
steps: 30000
wall_s: 619.2
to_target: null
evaluations:
- steps: 2500
  wall_s: 36.4
  success_rate: 0.0
  median_error_m: 0.06181964188696357
  eval_wall_s: 7.2
  load_avg_1min: 1.96
- steps: 5000
  wall_s: 96.1
  success_rate: 0.0
  median_error_m: 0.023907490732487845
  eval_wall_s: 6.5
  load_avg_1min: 2.13
- steps: 7500
  wall_s: 149.0
  success_rate: 0.15
  median_error_m: 0.00908277661786834
  eval_wall_s: 5.8
  load_avg_1min: 2.05
- steps: 10000
  wall_s: 201.6
  success_rate: 0.6
  median_error_m: 0.004000226861195535
  eval_wall_s: 2.7
  load_avg_1min: 2.13
- steps: 12500
  wall_s: 252.9
  success_rate: 0.25
  median_error_m: 0.006269713589114309
  eval_wall_s: 5.0
  load_avg_1min: 2.08
- steps: 15000
  wall_s: 305.7
  success_rate: 0.95
  median_error_m: 0.002229523056597557
  eval_wall_s: 0.6
  load_avg_1min: 2.16
- steps: 17500
  wall_s: 361.2
  success_rate: 1.0
  median_error_m: 0.0027319852722062802
  eval_wall_s: 0.7
  load_avg_1min: 2.14
- steps: 20000
  wall_s: 421.8
  success_rate: 0.7
  median_error_m: 0.0041349510310448746
  eval_wall_s: 2.1
  load_avg_1min: 2.25
- steps: 22500
  wall_s: 472.4
  success_rate: 0.6
  median_error_m: 0.004012668444105402
  eval_wall_s: 2.8
  load_avg_1min: 2.03
- steps: 25000
  wall_s: 519.5
  success_rate: 0.35
  median_error_m: 0.005899480921652893
  eval_wall_s: 4.6
  load_avg_1min: 2.01
- steps: 27500
  wall_s: 569.4
  success_rate: 0.3
  median_error_m: 0.006119904936864252
  eval_wall_s: 5.0
  load_avg_1min: 2.0
- steps: 30000
  wall_s: 619.2
  success_rate: 0.25
  median_error_m: 0.006876073938480054
  eval_wall_s: 5.7
  load_avg_1min: 2.02
steps_per_s: 48.5
