task: position
algo: sac
arm: her-sac-slim-fused-margin
seed: 0
conf_file: zoo_configs/recipes/her/sac.yml
hyper_overrides:
  replay_buffer_class: tasks.policies.her_buffer.SlimHerReplayBuffer
  policy_kwargs: dict(net_arch=[256, 256], optimizer_kwargs=dict(fused=True))
env_overrides: {}
protocol: 2
eval_every: 1250
target: success >= 95% and median final distance <= 2 mm on check seeds 3000-3019,
  then scored on held-out seeds 1000-1019
steps: 8750
wall_s: 168.3
to_target:
  steps: 8750
  wall_s: 168.3
evaluations:
- steps: 1250
  wall_s: 6.0
  success_rate: 0.0
  median_error_m: 0.10542228028484396
  eval_wall_s: 6.0
  load_avg_1min: 1.83
- steps: 2500
  wall_s: 29.9
  success_rate: 0.0
  median_error_m: 0.05057161580627638
  eval_wall_s: 6.6
  load_avg_1min: 1.95
- steps: 3750
  wall_s: 56.3
  success_rate: 0.0
  median_error_m: 0.02174660864913842
  eval_wall_s: 6.8
  load_avg_1min: 2.03
- steps: 5000
  wall_s: 82.8
  success_rate: 0.0
  median_error_m: 0.012928270455969216
  eval_wall_s: 6.3
  load_avg_1min: 2.02
- steps: 6250
  wall_s: 109.9
  success_rate: 0.7
  median_error_m: 0.0046298659706520435
  eval_wall_s: 2.2
  load_avg_1min: 2.01
- steps: 7500
  wall_s: 138.7
  success_rate: 1.0
  median_error_m: 0.002047610952017594
  eval_wall_s: 0.4
  load_avg_1min: 2.07
- steps: 8750
  wall_s: 168.3
  success_rate: 1.0
  median_error_m: 0.001483747305345526
  eval_wall_s: 0.6
  load_avg_1min: 2.04
check_target:
- 1.0
- 0.0015
steps_per_s: 52.0
held_out:
  success_rate: 1.0
  median_error_m: 0.001547334512777478
