task: position
algo: crossq
arm: crossq-qf256
seed: 2
conf_file: zoo_configs/crossq.yml
hyper_overrides:
  policy_kwargs: dict(net_arch=dict(pi=[256, 256], qf=[256, 256]))
env_overrides: {}
protocol: 2
eval_every: 2500
target: success >= 95% and median final distance <= 2 mm on check seeds 3000-3019,
  then scored on held-out seeds 1000-1019
steps: 22500
wall_s: 701.6
to_target:
  steps: 22500
  wall_s: 701.6
evaluations:
- steps: 2500
  wall_s: 48.8
  success_rate: 0.0
  median_error_m: 0.02812782854387185
  eval_wall_s: 8.0
  load_avg_1min: 2.23
- steps: 5000
  wall_s: 125.7
  success_rate: 0.3
  median_error_m: 0.006779742870443073
  eval_wall_s: 5.8
  load_avg_1min: 2.15
- steps: 7500
  wall_s: 216.3
  success_rate: 0.7
  median_error_m: 0.0037950989237351637
  eval_wall_s: 2.7
  load_avg_1min: 1.94
- steps: 10000
  wall_s: 298.8
  success_rate: 0.65
  median_error_m: 0.0037773351889792053
  eval_wall_s: 4.0
  load_avg_1min: 1.94
- steps: 12500
  wall_s: 375.1
  success_rate: 0.35
  median_error_m: 0.006680021395843673
  eval_wall_s: 5.2
  load_avg_1min: 2.14
- steps: 15000
  wall_s: 453.4
  success_rate: 0.6
  median_error_m: 0.0031816429782510498
  eval_wall_s: 3.4
  load_avg_1min: 2.26
- steps: 17500
  wall_s: 542.0
  success_rate: 0.55
  median_error_m: 0.004629761678642518
  eval_wall_s: 4.9
  load_avg_1min: 2.25
- steps: 20000
  wall_s: 622.3
  success_rate: 0.8
  median_error_m: 0.0031211539906323923
  eval_wall_s: 1.8
  load_avg_1min: 2.05
- steps: 22500
  wall_s: 701.6
  success_rate: 1.0
  median_error_m: 0.0014481380670126774
  eval_wall_s: 0.5
  load_avg_1min: 2.14
steps_per_s: 32.1
held_out:
  success_rate: 1.0
  median_error_m: 0.0019959448233307707
