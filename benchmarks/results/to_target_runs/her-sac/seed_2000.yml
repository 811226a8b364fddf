task: position
algo: sac
arm: her-sac
seed: 2000
conf_file: zoo_configs/recipes/her/sac.yml
hyper_overrides: {}
env_overrides: {}
protocol: 2
target: success >= 95% and median final distance <= 2 mm on check seeds 3000-3019,
  then scored on held-out seeds 1000-1019
steps: 12500
wall_s: 410.7
to_target:
  steps: 12500
  wall_s: 410.7
evaluations:
- steps: 2500
  wall_s: 65.3
  success_rate: 0.0
  median_error_m: 0.02396916645904393
  eval_wall_s: 10.4
  load_avg_1min: 2.94
- steps: 5000
  wall_s: 163.7
  success_rate: 0.05
  median_error_m: 0.013541449360740612
  eval_wall_s: 9.2
  load_avg_1min: 2.98
- steps: 7500
  wall_s: 257.5
  success_rate: 0.45
  median_error_m: 0.005733991149795245
  eval_wall_s: 6.4
  load_avg_1min: 2.92
- steps: 10000
  wall_s: 343.4
  success_rate: 0.95
  median_error_m: 0.0022101513477048853
  eval_wall_s: 0.8
  load_avg_1min: 2.54
- steps: 12500
  wall_s: 410.7
  success_rate: 1.0
  median_error_m: 0.0015962107832718088
  eval_wall_s: 0.4
  load_avg_1min: 2.16
steps_per_s: 30.4
held_out:
  success_rate: 1.0
  median_error_m: 0.002055836777873898
