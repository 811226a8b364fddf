task: position
algo: sac
arm: her-sac-w64-slim
seed: 2
conf_file: zoo_configs/recipes/her/sac.yml
hyper_overrides:
  policy_kwargs: dict(net_arch=[64, 64])
  replay_buffer_class: tasks.policies.her_buffer.SlimHerReplayBuffer
env_overrides: {}
protocol: 2
target: success >= 95% and median final distance <= 2 mm on check seeds 3000-3019,
  then scored on held-out seeds 1000-1019
steps: 15000
wall_s: 151.4
to_target:
  steps: 15000
  wall_s: 151.4
evaluations:
- steps: 2500
  wall_s: 16.5
  success_rate: 0.0
  median_error_m: 0.10557513299599677
  eval_wall_s: 6.0
  load_avg_1min: 1.07
- steps: 5000
  wall_s: 42.6
  success_rate: 0.0
  median_error_m: 0.02576752008520889
  eval_wall_s: 6.1
  load_avg_1min: 1.12
- steps: 7500
  wall_s: 69.5
  success_rate: 0.95
  median_error_m: 0.003763700551304136
  eval_wall_s: 0.7
  load_avg_1min: 1.42
- steps: 10000
  wall_s: 97.3
  success_rate: 0.6
  median_error_m: 0.0028808376778748646
  eval_wall_s: 2.7
  load_avg_1min: 1.65
- steps: 12500
  wall_s: 124.7
  success_rate: 1.0
  median_error_m: 0.002273861172811242
  eval_wall_s: 0.3
  load_avg_1min: 1.79
- steps: 15000
  wall_s: 151.4
  success_rate: 1.0
  median_error_m: 0.0014821179310967934
  eval_wall_s: 0.3
  load_avg_1min: 1.86
steps_per_s: 99.1
held_out:
  success_rate: 1.0
  median_error_m: 0.0016467934587159885
