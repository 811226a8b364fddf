task: position
algo: tqc
arm: her-tqc-w64-slim
seed: 2000
conf_file: zoo_configs/recipes/her/sac.yml
hyper_overrides:
  policy_kwargs: dict(net_arch=[64, 64])
  replay_buffer_class: tasks.policies.her_buffer.SlimHerReplayBuffer
env_overrides: {}
protocol: 2
target: success >= 95% and median final distance <= 2 mm on check seeds 3000-3019,
  then scored on held-out seeds 1000-1019
steps: 25000
wall_s: 626.4
to_target:
  steps: 25000
  wall_s: 626.4
evaluations:
- steps: 2500
  wall_s: 39.6
  success_rate: 0.0
  median_error_m: 0.11044601534526143
  eval_wall_s: 6.6
  load_avg_1min: 1.12
- steps: 5000
  wall_s: 98.9
  success_rate: 0.1
  median_error_m: 0.019479265934202256
  eval_wall_s: 7.7
  load_avg_1min: 1.04
- steps: 7500
  wall_s: 165.4
  success_rate: 0.2
  median_error_m: 0.0062913279500693125
  eval_wall_s: 6.5
  load_avg_1min: 1.01
- steps: 10000
  wall_s: 227.0
  success_rate: 0.3
  median_error_m: 0.006674037934143904
  eval_wall_s: 4.7
  load_avg_1min: 1.0
- steps: 12500
  wall_s: 302.6
  success_rate: 0.65
  median_error_m: 0.00473646840372908
  eval_wall_s: 4.4
  load_avg_1min: 1.0
- steps: 15000
  wall_s: 368.0
  success_rate: 0.6
  median_error_m: 0.0029761042906011727
  eval_wall_s: 3.2
  load_avg_1min: 1.0
- steps: 17500
  wall_s: 429.9
  success_rate: 0.95
  median_error_m: 0.0026971466868850177
  eval_wall_s: 0.7
  load_avg_1min: 1.0
- steps: 20000
  wall_s: 499.5
  success_rate: 0.75
  median_error_m: 0.004433945307202534
  eval_wall_s: 2.1
  load_avg_1min: 1.15
- steps: 22500
  wall_s: 565.9
  success_rate: 1.0
  median_error_m: 0.00249467748207963
  eval_wall_s: 0.3
  load_avg_1min: 1.77
- steps: 25000
  wall_s: 626.4
  success_rate: 0.95
  median_error_m: 0.0010074732211371405
  eval_wall_s: 0.7
  load_avg_1min: 1.84
steps_per_s: 39.9
held_out:
  success_rate: 1.0
  median_error_m: 0.0010068529779780264
