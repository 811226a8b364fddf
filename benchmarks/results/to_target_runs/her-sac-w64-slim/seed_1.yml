task: position
algo: sac
arm: her-sac-w64-slim
seed: 1
conf_file: zoo_configs/recipes/her/sac.yml
hyper_overrides:
  policy_kwargs: dict(net_arch=[64, 64])
  replay_buffer_class: tasks.policies.her_buffer.SlimHerReplayBuffer
env_overrides: {}
protocol: 2
target: success >= 95% and median final distance <= 2 mm on check seeds 3000-3019,
  then scored on held-out seeds 1000-1019
steps: 15000
wall_s: 174.9
to_target:
  steps: 15000
  wall_s: 174.9
evaluations:
- steps: 2500
  wall_s: 19.5
  success_rate: 0.0
  median_error_m: 0.05250918829253193
  eval_wall_s: 6.7
  load_avg_1min: 2.01
- steps: 5000
  wall_s: 56.3
  success_rate: 0.1
  median_error_m: 0.009520827239112996
  eval_wall_s: 6.3
  load_avg_1min: 1.84
- steps: 7500
  wall_s: 88.2
  success_rate: 0.9
  median_error_m: 0.0034715437091993647
  eval_wall_s: 1.0
  load_avg_1min: 1.51
- steps: 10000
  wall_s: 118.6
  success_rate: 0.85
  median_error_m: 0.0037833140763627636
  eval_wall_s: 1.3
  load_avg_1min: 1.28
- steps: 12500
  wall_s: 147.6
  success_rate: 0.9
  median_error_m: 0.0023561005932617057
  eval_wall_s: 1.0
  load_avg_1min: 1.17
- steps: 15000
  wall_s: 174.9
  success_rate: 1.0
  median_error_m: 0.0015492522277748182
  eval_wall_s: 0.4
  load_avg_1min: 1.11
steps_per_s: 85.8
held_out:
  success_rate: 1.0
  median_error_m: 0.0009946926965580221
