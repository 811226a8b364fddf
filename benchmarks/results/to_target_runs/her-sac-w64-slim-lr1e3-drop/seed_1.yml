task: position
algo: sac
arm: her-sac-w64-slim-lr1e3-drop
seed: 1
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
steps: 6250
wall_s: 71.0
to_target:
  steps: 6250
  wall_s: 71.0
evaluations:
- steps: 1250
  wall_s: 4.4
  success_rate: 0.0
  median_error_m: 0.0902677196054904
  eval_wall_s: 6.9
  load_avg_1min: 1.92
- steps: 2500
  wall_s: 20.4
  success_rate: 0.0
  median_error_m: 0.018702750977112076
  eval_wall_s: 6.5
  load_avg_1min: 1.94
- steps: 3750
  wall_s: 37.1
  success_rate: 0.15
  median_error_m: 0.008338252760227404
  eval_wall_s: 5.5
  load_avg_1min: 1.96
- steps: 5000
  wall_s: 54.8
  success_rate: 0.85
  median_error_m: 0.00252813989939787
  eval_wall_s: 1.3
  load_avg_1min: 1.97
- steps: 6250
  wall_s: 71.0
  success_rate: 0.95
  median_error_m: 0.0019738412064122324
  eval_wall_s: 0.6
  load_avg_1min: 1.98
lr_after:
- 5000
- 0.0003
steps_per_s: 88.0
held_out:
  success_rate: 0.95
  median_error_m: 0.0022803543130382525
