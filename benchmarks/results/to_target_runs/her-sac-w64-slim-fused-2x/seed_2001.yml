task: position
algo: sac
arm: her-sac-w64-slim-fused-2x
seed: 2001
conf_file: zoo_configs/recipes/her/sac.yml
hyper_overrides:
  replay_buffer_class: tasks.policies.her_buffer.SlimHerReplayBuffer
  policy_kwargs: dict(net_arch=[64, 64], optimizer_kwargs=dict(fused=True))
env_overrides: {}
protocol: 2
eval_every: 1250
target: success >= 95% and median final distance <= 2 mm on check seeds 3000-3019,
  then scored on held-out seeds 1000-1019
steps: 12500
wall_s: 89.5
to_target:
  steps: 12500
  wall_s: 89.5
evaluations:
- steps: 1250
  wall_s: 3.2
  success_rate: 0.0
  median_error_m: 0.15552338450960118
  eval_wall_s: 5.8
  load_avg_1min: 1.99
- steps: 2500
  wall_s: 12.3
  success_rate: 0.0
  median_error_m: 0.08016022815775843
  eval_wall_s: 5.8
  load_avg_1min: 2.0
- steps: 3750
  wall_s: 22.0
  success_rate: 0.0
  median_error_m: 0.026639820111930883
  eval_wall_s: 5.9
  load_avg_1min: 2.0
- steps: 5000
  wall_s: 31.8
  success_rate: 0.15
  median_error_m: 0.009548065427763427
  eval_wall_s: 5.1
  load_avg_1min: 2.0
- steps: 6250
  wall_s: 41.5
  success_rate: 0.6
  median_error_m: 0.0046337258674351385
  eval_wall_s: 2.5
  load_avg_1min: 2.0
- steps: 7500
  wall_s: 51.5
  success_rate: 0.85
  median_error_m: 0.0038667648688985776
  eval_wall_s: 1.2
  load_avg_1min: 2.0
- steps: 8750
  wall_s: 61.0
  success_rate: 0.9
  median_error_m: 0.0032871115688769123
  eval_wall_s: 0.9
  load_avg_1min: 2.0
- steps: 10000
  wall_s: 70.4
  success_rate: 1.0
  median_error_m: 0.0024735052685772372
  eval_wall_s: 0.3
  load_avg_1min: 2.0
- steps: 11250
  wall_s: 80.1
  success_rate: 0.95
  median_error_m: 0.001500117501255505
  eval_wall_s: 0.6
  load_avg_1min: 2.0
- steps: 12500
  wall_s: 89.5
  success_rate: 0.95
  median_error_m: 0.0009816794318963046
  eval_wall_s: 0.6
  load_avg_1min: 2.0
confirm: 2
steps_per_s: 139.6
held_out:
  success_rate: 0.95
  median_error_m: 0.001082671192243315
