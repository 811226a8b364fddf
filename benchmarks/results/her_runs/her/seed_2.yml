task: position
algo: sac
arm: her
seed: 2
conf_file: zoo_configs/recipes/her/sac.yml
hyper_overrides: {}
env_overrides: {}
protocol: 2
target: success >= 95% and median final distance <= 2 mm on check seeds 3000-3019,
  then scored on held-out seeds 1000-1019
steps: 10000
wall_s: 306.4
to_target:
  steps: 10000
  wall_s: 306.4
evaluations:
- steps: 5000
  wall_s: 136.3
  success_rate: 0.1
  median_error_m: 0.0132357375252285
  eval_wall_s: 9.5
  load_avg_1min: 2.0
- steps: 10000
  wall_s: 306.4
  success_rate: 1.0
  median_error_m: 0.001876542920618158
  eval_wall_s: 0.5
  load_avg_1min: 2.0
steps_per_s: 32.6
held_out:
  success_rate: 1.0
  median_error_m: 0.0018986558548596069
