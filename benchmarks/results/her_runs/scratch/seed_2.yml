task: position
algo: sac
arm: scratch
seed: 2
conf_file: zoo_configs/sac.yml
hyper_overrides: {}
env_overrides: {}
protocol: 2
target: success >= 95% and median final distance <= 2 mm on check seeds 3000-3019,
  then scored on held-out seeds 1000-1019
steps: 50000
wall_s: 1232.5
to_target: null
evaluations:
- steps: 5000
  wall_s: 99.4
  success_rate: 0.0
  median_error_m: 0.0160690614021898
  eval_wall_s: 8.5
  load_avg_1min: 2.0
- steps: 10000
  wall_s: 230.3
  success_rate: 0.85
  median_error_m: 0.0023779231876192085
  eval_wall_s: 1.9
  load_avg_1min: 1.67
- steps: 15000
  wall_s: 363.8
  success_rate: 1.0
  median_error_m: 0.002708053179632364
  eval_wall_s: 0.7
  load_avg_1min: 1.07
- steps: 20000
  wall_s: 496.1
  success_rate: 0.75
  median_error_m: 0.003592841522889836
  eval_wall_s: 2.1
  load_avg_1min: 1.42
- steps: 25000
  wall_s: 615.1
  success_rate: 1.0
  median_error_m: 0.0026264715667341973
  eval_wall_s: 0.5
  load_avg_1min: 1.56
- steps: 30000
  wall_s: 732.8
  success_rate: 0.9
  median_error_m: 0.003878243322111608
  eval_wall_s: 1.1
  load_avg_1min: 1.9
- steps: 35000
  wall_s: 851.8
  success_rate: 1.0
  median_error_m: 0.00274179346068929
  eval_wall_s: 0.4
  load_avg_1min: 1.13
- steps: 40000
  wall_s: 981.8
  success_rate: 1.0
  median_error_m: 0.003439314302234742
  eval_wall_s: 0.4
  load_avg_1min: 1.01
- steps: 45000
  wall_s: 1114.1
  success_rate: 1.0
  median_error_m: 0.0030268558061930465
  eval_wall_s: 0.4
  load_avg_1min: 1.0
- steps: 50000
  wall_s: 1232.5
  success_rate: 1.0
  median_error_m: 0.0024055476650407847
  eval_wall_s: 0.4
  load_avg_1min: 1.0
steps_per_s: 40.6
