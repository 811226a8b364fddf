task: position
algo: sac
arm: her-sac-w64
seed: 2000
conf_file: zoo_configs/recipes/her/sac.yml
hyper_overrides:
  policy_kwargs: dict(net_arch=[64, 64])
env_overrides: {}
protocol: 2
target: success >= 95% and median final distance <= 2 mm on check seeds 3000-3019,
  then scored on held-out seeds 1000-1019
steps: 12500
wall_s: 220.5
to_target:
  steps: 12500
  wall_s: 220.5
evaluations:
- steps: 2500
  wall_s: 29.5
  success_rate: 0.0
  median_error_m: 0.07606553429104687
  eval_wall_s: 8.1
  load_avg_1min: 1.43
- steps: 5000
  wall_s: 80.4
  success_rate: 0.1
  median_error_m: 0.012428850652720537
  eval_wall_s: 6.2
  load_avg_1min: 1.69
- steps: 7500
  wall_s: 121.7
  success_rate: 0.45
  median_error_m: 0.005230449165106463
  eval_wall_s: 4.8
  load_avg_1min: 1.46
- steps: 10000
  wall_s: 173.0
  success_rate: 0.95
  median_error_m: 0.0028840116520602345
  eval_wall_s: 0.7
  load_avg_1min: 1.2
- steps: 12500
  wall_s: 220.5
  success_rate: 1.0
  median_error_m: 0.0016282615399998341
  eval_wall_s: 0.4
  load_avg_1min: 1.08
steps_per_s: 56.7
held_out:
  success_rate: 1.0
  median_error_m: 0.0017337244821049296
