task: position
algo: sac
arm: scratch
seed: 1
conf_file: zoo_configs/sac.yml
hyper_overrides: {}
env_overrides: {}
protocol: 2
target: success >= 95% and median final distance <= 2 mm on check seeds 3000-3019,
  then scored on held-out seeds 1000-1019
steps: 50000
wall_s: 1173.2
to_target: null
evaluations:
- steps: 5000
  wall_s: 81.4
  success_rate: 0.15
  median_error_m: 0.014161431485136667
  eval_wall_s: 6.1
  load_avg_1min: 2.12
- steps: 10000
  wall_s: 196.0
  success_rate: 1.0
  median_error_m: 0.002303324029575665
  eval_wall_s: 0.4
  load_avg_1min: 2.08
- steps: 15000
  wall_s: 326.9
  success_rate: 0.7
  median_error_m: 0.003412865652017597
  eval_wall_s: 3.6
  load_avg_1min: 2.08
- steps: 20000
  wall_s: 432.8
  success_rate: 1.0
  median_error_m: 0.0031392918198664523
  eval_wall_s: 0.5
  load_avg_1min: 2.01
- steps: 25000
  wall_s: 538.1
  success_rate: 0.95
  median_error_m: 0.003001260447339194
  eval_wall_s: 0.9
  load_avg_1min: 2.0
- steps: 30000
  wall_s: 656.7
  success_rate: 1.0
  median_error_m: 0.004021010455602148
  eval_wall_s: 0.5
  load_avg_1min: 2.06
- steps: 35000
  wall_s: 784.0
  success_rate: 0.95
  median_error_m: 0.004168078398710945
  eval_wall_s: 0.8
  load_avg_1min: 2.02
- steps: 40000
  wall_s: 917.7
  success_rate: 0.9
  median_error_m: 0.004120043895099585
  eval_wall_s: 1.2
  load_avg_1min: 2.0
- steps: 45000
  wall_s: 1036.2
  success_rate: 0.95
  median_error_m: 0.0034977922866538625
  eval_wall_s: 0.7
  load_avg_1min: 2.03
- steps: 50000
  wall_s: 1173.2
  success_rate: 1.0
  median_error_m: 0.0025919120855982317
  eval_wall_s: 0.4
  load_avg_1min: 2.01
steps_per_s: 42.6
