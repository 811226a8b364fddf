task: position
algo: sac
arm: her-sac-w64-utd0.5
seed: 2000
conf_file: zoo_configs/recipes/her/sac.yml
hyper_overrides:
  policy_kwargs: dict(net_arch=[64, 64])
  train_freq: 2
  gradient_steps: 1
env_overrides: {}
protocol: 2
target: success >= 95% and median final distance <= 2 mm on check seeds 3000-3019,
  then scored on held-out seeds 1000-1019
steps: 30000
wall_s: 347.9
to_target: null
evaluations:
- steps: 2500
  wall_s: 15.7
  success_rate: 0.0
  median_error_m: 0.09041614211135054
  eval_wall_s: 8.0
  load_avg_1min: 1.29
- steps: 5000
  wall_s: 39.5
  success_rate: 0.0
  median_error_m: 0.03499876374360397
  eval_wall_s: 6.7
  load_avg_1min: 1.18
- steps: 7500
  wall_s: 67.2
  success_rate: 0.1
  median_error_m: 0.014952656534360401
  eval_wall_s: 8.6
  load_avg_1min: 1.09
- steps: 10000
  wall_s: 97.3
  success_rate: 0.35
  median_error_m: 0.007706652849833764
  eval_wall_s: 4.5
  load_avg_1min: 1.05
- steps: 12500
  wall_s: 123.7
  success_rate: 0.4
  median_error_m: 0.005625406046585794
  eval_wall_s: 4.4
  load_avg_1min: 1.03
- steps: 15000
  wall_s: 148.9
  success_rate: 0.6
  median_error_m: 0.004777537463913312
  eval_wall_s: 3.3
  load_avg_1min: 1.02
- steps: 17500
  wall_s: 171.9
  success_rate: 0.9
  median_error_m: 0.0029122352968590933
  eval_wall_s: 1.3
  load_avg_1min: 1.01
- steps: 20000
  wall_s: 196.4
  success_rate: 0.9
  median_error_m: 0.002445165133867969
  eval_wall_s: 1.6
  load_avg_1min: 1.31
- steps: 22500
  wall_s: 233.4
  success_rate: 1.0
  median_error_m: 0.002058537292568459
  eval_wall_s: 0.6
  load_avg_1min: 2.06
- steps: 25000
  wall_s: 268.4
  success_rate: 1.0
  median_error_m: 0.002720254368110182
  eval_wall_s: 0.7
  load_avg_1min: 2.52
- steps: 27500
  wall_s: 307.2
  success_rate: 0.9
  median_error_m: 0.002859754625565412
  eval_wall_s: 2.3
  load_avg_1min: 2.78
- steps: 30000
  wall_s: 347.9
  success_rate: 0.85
  median_error_m: 0.003067814920560707
  eval_wall_s: 3.0
  load_avg_1min: 2.9
steps_per_s: 86.2
