task: position
algo: sac
arm: her-sac-w64-slim-lr1e3-drop
seed: 2002
conf_file: zoo_configs/recipes/her/sac.yml
hyper_overrides:
  policy_kwargs: dict(net_arch=[64, 64])
  replay_buffer_class: tasks.policies.her_buffer.SlimHerReplayBuffer
  learning_rate: 0.001
env_overrides: {}
protocol: 2
eval_every: 1250
target: success >= 95% and median final distance <= 2 mm on check seeds 3000-3019,
  then scored on held-out seeds 1000-1019
steps: 7500
wall_s: 188.3
to_target:
  steps: 7500
  wall_s: 188.3
evaluations:
- steps: 1250
  wall_s: 17.0
  success_rate: 0.0
  median_error_m: 0.0938696166397324
  eval_wall_s: 20.8
  load_avg_1min: 2.94
- steps: 2500
  wall_s: 62.6
  success_rate: 0.0
  median_error_m: 0.048736575503008306
  eval_wall_s: 23.1
  load_avg_1min: 3.64
- steps: 3750
  wall_s: 108.2
  success_rate: 0.0
  median_error_m: 0.0474478176569328
  eval_wall_s: 12.5
  load_avg_1min: 3.64
- steps: 5000
  wall_s: 134.9
  success_rate: 0.05
  median_error_m: 0.027135115537389256
  eval_wall_s: 9.7
  load_avg_1min: 3.36
- steps: 6250
  wall_s: 160.5
  success_rate: 0.5
  median_error_m: 0.005916860244692497
  eval_wall_s: 6.2
  load_avg_1min: 3.22
- steps: 7500
  wall_s: 188.3
  success_rate: 1.0
  median_error_m: 0.0017052785110058424
  eval_wall_s: 0.9
  load_avg_1min: 3.13
lr_after:
- 5000
- 0.0003
steps_per_s: 39.8
held_out:
  success_rate: 1.0
  median_error_m: 0.0018496892440182803
