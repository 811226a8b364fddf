task: position
algo: sac
arm: her-sac-w64-slim-lr1e3-b512
seed: 2002
conf_file: zoo_configs/recipes/her/sac.yml
hyper_overrides:
  policy_kwargs: dict(net_arch=[64, 64])
  replay_buffer_class: tasks.policies.her_buffer.SlimHerReplayBuffer
  learning_rate: 0.001
  batch_size: 512
env_overrides: {}
protocol: 2
eval_every: 1250
target: success >= 95% and median final distance <= 2 mm on check seeds 3000-3019,
  then scored on held-out seeds 1000-1019
steps: 10000
wall_s: 400.5
to_target: null
evaluations:
- steps: 1250
  wall_s: 9.5
  success_rate: 0.0
  median_error_m: 0.11893878764991445
  eval_wall_s: 14.0
  load_avg_1min: 2.7
- steps: 2500
  wall_s: 50.6
  success_rate: 0.0
  median_error_m: 0.04783608232526616
  eval_wall_s: 16.0
  load_avg_1min: 2.89
- steps: 3750
  wall_s: 94.1
  success_rate: 0.0
  median_error_m: 0.04784023012984048
  eval_wall_s: 7.3
  load_avg_1min: 2.73
- steps: 5000
  wall_s: 140.6
  success_rate: 0.2
  median_error_m: 0.029220363567374175
  eval_wall_s: 20.7
  load_avg_1min: 3.27
- steps: 6250
  wall_s: 207.2
  success_rate: 0.4
  median_error_m: 0.008842952093643192
  eval_wall_s: 12.1
  load_avg_1min: 3.77
- steps: 7500
  wall_s: 262.2
  success_rate: 0.8
  median_error_m: 0.0014561087993682836
  eval_wall_s: 5.8
  load_avg_1min: 3.83
- steps: 8750
  wall_s: 333.1
  success_rate: 0.35
  median_error_m: 0.010503534110169254
  eval_wall_s: 14.8
  load_avg_1min: 3.84
- steps: 10000
  wall_s: 400.5
  success_rate: 0.5
  median_error_m: 0.005224625613197
  eval_wall_s: 13.4
  load_avg_1min: 3.86
steps_per_s: 25.0
