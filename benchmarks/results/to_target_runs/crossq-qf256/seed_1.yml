task: position
algo: crossq
arm: crossq-qf256
seed: 1
conf_file: zoo_configs/crossq.yml
hyper_overrides:
  policy_kwargs: dict(net_arch=dict(pi=[256, 256], qf=[256, 256]))
env_overrides: {}
protocol: 2
eval_every: 2500
target: success >= 95% and median final distance <= 2 mm on check seeds 3000-3019,
  then scored on held-out seeds 1000-1019
steps: 25000
wall_s: 835.6
to_target:
  steps: 25000
  wall_s: 835.6
evaluations:
- steps: 2500
  wall_s: 79.2
  success_rate: 0.0
  median_error_m: 0.028287399807957074
  eval_wall_s: 13.8
  load_avg_1min: 3.03
- steps: 5000
  wall_s: 187.4
  success_rate: 0.25
  median_error_m: 0.0077321512723435
  eval_wall_s: 10.6
  load_avg_1min: 2.94
- steps: 7500
  wall_s: 285.9
  success_rate: 0.8
  median_error_m: 0.0028050349464201684
  eval_wall_s: 2.2
  load_avg_1min: 2.47
- steps: 10000
  wall_s: 356.2
  success_rate: 0.55
  median_error_m: 0.004300956654128742
  eval_wall_s: 3.3
  load_avg_1min: 2.08
- steps: 12500
  wall_s: 426.9
  success_rate: 0.65
  median_error_m: 0.003917868737955391
  eval_wall_s: 2.7
  load_avg_1min: 2.02
- steps: 15000
  wall_s: 496.6
  success_rate: 0.8
  median_error_m: 0.004410448730043588
  eval_wall_s: 1.8
  load_avg_1min: 1.96
- steps: 17500
  wall_s: 578.2
  success_rate: 0.8
  median_error_m: 0.003607744532836653
  eval_wall_s: 1.9
  load_avg_1min: 2.13
- steps: 20000
  wall_s: 660.3
  success_rate: 0.85
  median_error_m: 0.002990570957616398
  eval_wall_s: 1.5
  load_avg_1min: 2.03
- steps: 22500
  wall_s: 738.6
  success_rate: 1.0
  median_error_m: 0.0031948122014155943
  eval_wall_s: 0.9
  load_avg_1min: 2.01
- steps: 25000
  wall_s: 835.6
  success_rate: 1.0
  median_error_m: 0.001779821666554293
  eval_wall_s: 0.6
  load_avg_1min: 2.33
steps_per_s: 29.9
held_out:
  success_rate: 0.75
  median_error_m: 0.002440671941915547
