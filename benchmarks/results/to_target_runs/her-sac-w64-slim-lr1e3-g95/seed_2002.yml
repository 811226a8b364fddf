task: position
algo: sac
arm: her-sac-w64-slim-lr1e3-g95
seed: 2002
conf_file: zoo_configs/recipes/her/sac.yml
hyper_overrides:
  policy_kwargs: dict(net_arch=[64, 64])
  replay_buffer_class: tasks.policies.her_buffer.SlimHerReplayBuffer
  learning_rate: 0.001
  gamma: 0.95
env_overrides: {}
protocol: 2
eval_every: 1250
target: success >= 95% and median final distance <= 2 mm on check seeds 3000-3019,
  then scored on held-out seeds 1000-1019
steps: 11250
wall_s: 342.8
to_target:
  steps: 11250
  wall_s: 342.8
evaluations:
- steps: 1250
  wall_s: 13.4
  success_rate: 0.0
  median_error_m: 0.09380929521185455
  eval_wall_s: 28.8
  load_avg_1min: 3.96
- steps: 2500
  wall_s: 53.8
  success_rate: 0.05
  median_error_m: 0.05081264853475352
  eval_wall_s: 14.8
  load_avg_1min: 4.06
- steps: 3750
  wall_s: 81.1
  success_rate: 0.05
  median_error_m: 0.046700148158832375
  eval_wall_s: 13.8
  load_avg_1min: 3.76
- steps: 5000
  wall_s: 120.4
  success_rate: 0.05
  median_error_m: 0.026783273636963634
  eval_wall_s: 16.5
  load_avg_1min: 3.91
- steps: 6250
  wall_s: 155.0
  success_rate: 0.85
  median_error_m: 0.0026215315527866427
  eval_wall_s: 3.5
  load_avg_1min: 3.9
- steps: 7500
  wall_s: 193.2
  success_rate: 0.45
  median_error_m: 0.005715607372101581
  eval_wall_s: 12.6
  load_avg_1min: 3.96
- steps: 8750
  wall_s: 241.4
  success_rate: 0.9
  median_error_m: 0.004984408881818469
  eval_wall_s: 6.9
  load_avg_1min: 4.27
- steps: 10000
  wall_s: 289.3
  success_rate: 0.95
  median_error_m: 0.0025624177093846482
  eval_wall_s: 2.0
  load_avg_1min: 4.21
- steps: 11250
  wall_s: 342.8
  success_rate: 1.0
  median_error_m: 0.001451283095067027
  eval_wall_s: 1.8
  load_avg_1min: 4.36
steps_per_s: 32.8
held_out:
  success_rate: 0.95
  median_error_m: 0.0013585415905266523
