task: position
algo: sac
arm: her-sac-w64-slim-lr1e3
seed: 2001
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
wall_s: 92.1
to_target:
  steps: 6250
  wall_s: 92.1
evaluations:
- steps: 1250
  wall_s: 5.3
  success_rate: 0.0
  median_error_m: 0.1437643962303447
  eval_wall_s: 7.3
  load_avg_1min: 0.82
- steps: 2500
  wall_s: 25.2
  success_rate: 0.0
  median_error_m: 0.037983620783430413
  eval_wall_s: 7.0
  load_avg_1min: 1.28
- steps: 3750
  wall_s: 43.8
  success_rate: 0.15
  median_error_m: 0.007776016432044779
  eval_wall_s: 5.8
  load_avg_1min: 1.53
- steps: 5000
  wall_s: 67.9
  success_rate: 1.0
  median_error_m: 0.0027896804462108236
  eval_wall_s: 0.4
  load_avg_1min: 1.97
- steps: 6250
  wall_s: 92.1
  success_rate: 1.0
  median_error_m: 0.001874948433157715
  eval_wall_s: 0.4
  load_avg_1min: 2.04
steps_per_s: 67.8
held_out:
  success_rate: 1.0
  median_error_m: 0.0017104795768698208
