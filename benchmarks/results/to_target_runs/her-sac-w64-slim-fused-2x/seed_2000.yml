task: position
algo: sac
arm: her-sac-w64-slim-fused-2x
seed: 2000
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
wall_s: 93.0
to_target:
  steps: 12500
  wall_s: 93.0
evaluations:
- steps: 1250
  wall_s: 2.9
  success_rate: 0.0
  median_error_m: 0.12351301051318356
  eval_wall_s: 6.9
  load_avg_1min: 1.72
- steps: 2500
  wall_s: 16.6
  success_rate: 0.0
  median_error_m: 0.07578696147161657
  eval_wall_s: 5.8
  load_avg_1min: 1.94
- steps: 3750
  wall_s: 26.2
  success_rate: 0.05
  median_error_m: 0.021675218774190534
  eval_wall_s: 5.6
  load_avg_1min: 1.95
- steps: 5000
  wall_s: 35.8
  success_rate: 0.0
  median_error_m: 0.010981567495690923
  eval_wall_s: 5.9
  load_avg_1min: 1.96
- steps: 6250
  wall_s: 45.7
  success_rate: 0.35
  median_error_m: 0.008105916810375677
  eval_wall_s: 3.9
  load_avg_1min: 1.97
- steps: 7500
  wall_s: 55.6
  success_rate: 0.5
  median_error_m: 0.005312099632502738
  eval_wall_s: 3.0
  load_avg_1min: 1.98
- steps: 8750
  wall_s: 65.0
  success_rate: 0.85
  median_error_m: 0.0034211757028695102
  eval_wall_s: 1.2
  load_avg_1min: 1.98
- steps: 10000
  wall_s: 74.3
  success_rate: 1.0
  median_error_m: 0.0022073434219169186
  eval_wall_s: 0.3
  load_avg_1min: 1.99
- steps: 11250
  wall_s: 83.7
  success_rate: 0.95
  median_error_m: 0.0013238436596546823
  eval_wall_s: 0.6
  load_avg_1min: 1.99
- steps: 12500
  wall_s: 93.0
  success_rate: 0.95
  median_error_m: 0.0012773638823241765
  eval_wall_s: 0.6
  load_avg_1min: 1.99
confirm: 2
steps_per_s: 134.4
held_out:
  success_rate: 0.9
  median_error_m: 0.0020369853737186184
