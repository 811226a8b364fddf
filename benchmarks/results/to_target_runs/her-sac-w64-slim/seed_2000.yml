task: position
algo: sac
arm: her-sac-w64-slim
seed: 2000
conf_file: zoo_configs/recipes/her/sac.yml
hyper_overrides:
  policy_kwargs: dict(net_arch=[64, 64])
  replay_buffer_class: tasks.policies.her_buffer.SlimHerReplayBuffer
env_overrides: {}
protocol: 2
target: success >= 95% and median final distance <= 2 mm on check seeds 3000-3019,
  then scored on held-out seeds 1000-1019
steps: 12500
wall_s: 142.3
to_target:
  steps: 12500
  wall_s: 142.3
evaluations:
- steps: 2500
  wall_s: 19.7
  success_rate: 0.0
  median_error_m: 0.07606553429104687
  eval_wall_s: 6.2
  load_avg_1min: 2.09
- steps: 5000
  wall_s: 49.5
  success_rate: 0.1
  median_error_m: 0.012428850652720537
  eval_wall_s: 6.4
  load_avg_1min: 2.05
- steps: 7500
  wall_s: 78.9
  success_rate: 0.45
  median_error_m: 0.005230449165106463
  eval_wall_s: 3.6
  load_avg_1min: 2.02
- steps: 10000
  wall_s: 110.7
  success_rate: 0.95
  median_error_m: 0.0028840116520602345
  eval_wall_s: 0.7
  load_avg_1min: 2.01
- steps: 12500
  wall_s: 142.3
  success_rate: 1.0
  median_error_m: 0.0016282615399998341
  eval_wall_s: 0.3
  load_avg_1min: 2.01
steps_per_s: 87.9
held_out:
  success_rate: 1.0
  median_error_m: 0.0017337244821049296
