task: position
algo: sac
arm: her-sac-w64-slim-lr1e3
seed: 2000
conf_file: zoo_configs/recipes/her/sac.yml
hyper_overrides:
  policy_kwargs: dict(net_arch=[64, 64])
  replay_buffer_class: tasks.policies.her_buffer.SlimHerReplayBuffer
  learning_rate: 0.001
env_overrides: {}
protocol: 2
eval_every: 1250
target: success >= 95% and median final distance <= 2 mm on check seeds 3000-3019,
  then scored on held-out seeds 1000-1019
steps: 6250
wall_s: 88.4
to_target:
  steps: 6250
  wall_s: 88.4
evaluations:
- steps: 1250
  wall_s: 4.4
  success_rate: 0.0
  median_error_m: 0.11335431141025538
  eval_wall_s: 8.2
  load_avg_1min: 0.82
- steps: 2500
  wall_s: 22.7
  success_rate: 0.05
  median_error_m: 0.015701348161416787
  eval_wall_s: 6.3
  load_avg_1min: 1.28
- steps: 3750
  wall_s: 40.2
  success_rate: 0.15
  median_error_m: 0.008480711213127231
  eval_wall_s: 6.0
  load_avg_1min: 1.49
- steps: 5000
  wall_s: 62.6
  success_rate: 0.55
  median_error_m: 0.0049042062507065765
  eval_wall_s: 7.4
  load_avg_1min: 1.97
- steps: 6250
  wall_s: 88.4
  success_rate: 0.95
  median_error_m: 0.001607094229587552
  eval_wall_s: 0.9
  load_avg_1min: 1.96
steps_per_s: 70.7
held_out:
  success_rate: 0.9
  median_error_m: 0.00219117277232915
