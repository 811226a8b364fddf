task: position
algo: sac
arm: her
seed: 1
conf_file: zoo_configs/recipes/her/sac.yml
hyper_overrides: {}
env_overrides: {}
protocol: 2
target: success >= 95% and median final distance <= 2 mm on check seeds 3000-3019,
  then scored on held-out seeds 1000-1019
steps: 50000
wall_s: 3612.9
to_target: null
evaluations:
- steps: 5000
  wall_s: 408.0
  success_rate: 0.7
  median_error_m: 0.003323569832765731
  eval_wall_s: 5.6
  load_avg_1min: 4.25
- steps: 10000
  wall_s: 1134.2
  success_rate: 1.0
  median_error_m: 0.00295410701026971
  eval_wall_s: 4.0
  load_avg_1min: 4.78
- steps: 15000
  wall_s: 1775.0
  success_rate: 0.9
  median_error_m: 0.001593572923381275
  eval_wall_s: 5.4
  load_avg_1min: 4.28
- steps: 20000
  wall_s: 2038.3
  success_rate: 0.95
  median_error_m: 0.003952140996480402
  eval_wall_s: 1.8
  load_avg_1min: 5.03
- steps: 25000
  wall_s: 2278.1
  success_rate: 0.6
  median_error_m: 0.004977380044381179
  eval_wall_s: 8.5
  load_avg_1min: 3.01
- steps: 30000
  wall_s: 2592.4
  success_rate: 0.45
  median_error_m: 0.008472869219163296
  eval_wall_s: 15.2
  load_avg_1min: 3.29
- steps: 35000
  wall_s: 2920.1
  success_rate: 0.55
  median_error_m: 0.004475976105029084
  eval_wall_s: 8.4
  load_avg_1min: 3.03
- steps: 40000
  wall_s: 3172.9
  success_rate: 0.75
  median_error_m: 0.004165325409645749
  eval_wall_s: 6.0
  load_avg_1min: 3.06
- steps: 45000
  wall_s: 3422.5
  success_rate: 0.8
  median_error_m: 0.0024385002597292413
  eval_wall_s: 3.6
  load_avg_1min: 3.07
- steps: 50000
  wall_s: 3612.9
  success_rate: 0.85
  median_error_m: 0.0029852113479419394
  eval_wall_s: 1.8
  load_avg_1min: 2.36
steps_per_s: 13.8
