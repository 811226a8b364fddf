task: position
algo: sac
arm: scratch
seed: 0
conf_file: zoo_configs/sac.yml
hyper_overrides: {}
env_overrides: {}
target: success >= 95% and median final distance <= 2 mm on held-out seeds 1000-1019
steps: 15000
wall_s: 572.6
to_target: null
evaluations:
- steps: 5000
  wall_s: 179.7
  success_rate: 0.0
  median_error_m: 0.03243825021115403
  eval_wall_s: 16.9
  load_avg_1min: 7.17
- steps: 10000
  wall_s: 371.7
  success_rate: 0.4
  median_error_m: 0.007001980768450792
  eval_wall_s: 9.8
  load_avg_1min: 6.19
- steps: 15000
  wall_s: 572.6
  success_rate: 0.9
  median_error_m: 0.0021637317108201817
  eval_wall_s: 2.3
  load_avg_1min: 10.67
steps_per_s: 26.2
