task: position
algo: sac
arm: her
seed: 0
conf_file: zoo_configs/recipes/her/sac.yml
hyper_overrides: {}
env_overrides: {}
target: success >= 95% and median final distance <= 2 mm on held-out seeds 1000-1019
steps: 10000
wall_s: 571.4
to_target:
  steps: 10000
  wall_s: 571.4
evaluations:
- steps: 5000
  wall_s: 246.0
  success_rate: 0.0
  median_error_m: 0.01424799598105349
  eval_wall_s: 17.1
  load_avg_1min: 5.31
- steps: 10000
  wall_s: 571.4
  success_rate: 1.0
  median_error_m: 0.0019978124977421846
  eval_wall_s: 1.8
  load_avg_1min: 4.99
steps_per_s: 17.5
