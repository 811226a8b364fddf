task: position
algo: sac
arm: her-sac-w64-slim-fused-margin-utd0.5
seed: 0
conf_file: zoo_configs/recipes/her/sac.yml
hyper_overrides:
  replay_buffer_class: tasks.policies.her_buffer.SlimHerReplayBuffer
  policy_kwargs: dict(net_arch=[64, 64], optimizer_kwargs=dict(fused=True))
  train_freq: 2
  gradient_steps: 1
env_overrides: {}
protocol: 2
eval_every: 1250
target: success >= 95% and median final distance <= 2 mm on check seeds 3000-3019,
  then scored on held-out seeds 1000-1019
steps: 2500
wall_s: 14.2
to_target: null
evaluations:
- steps: 1250
  wall_s: 3.7
  success_rate: 0.0
  median_error_m: 0.11735385996095361
  eval_wall_s: 9.9
  load_avg_1min: 2.7
- steps: 2500
  wall_s: 14.2
  success_rate: 0.0
  median_error_m: 0.09883539333102287
  eval_wall_s: 7.2
  load_avg_1min: 2.69
check_target:
- 1.0
- 0.0015
steps_per_s: 175.8
