task: position
algo: sac
arm: her-sac-w64-slim-lr1e3-drop
seed: 2003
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
steps: 8750
wall_s: 215.0
to_target:
  steps: 8750
  wall_s: 215.0
evaluations:
- steps: 1250
  wall_s: 14.7
  success_rate: 0.0
  median_error_m: 0.13144139502077043
  eval_wall_s: 21.0
  load_avg_1min: 2.94
- steps: 2500
  wall_s: 62.9
  success_rate: 0.0
  median_error_m: 0.03902077427394546
  eval_wall_s: 23.9
  load_avg_1min: 3.64
- steps: 3750
  wall_s: 108.7
  success_rate: 0.2
  median_error_m: 0.005592374510194186
  eval_wall_s: 9.7
  load_avg_1min: 3.7
- steps: 5000
  wall_s: 137.5
  success_rate: 0.95
  median_error_m: 0.0023838264535687125
  eval_wall_s: 1.0
  load_avg_1min: 3.42
- steps: 6250
  wall_s: 162.8
  success_rate: 0.9
  median_error_m: 0.003202228865386604
  eval_wall_s: 1.6
  load_avg_1min: 3.26
- steps: 7500
  wall_s: 189.7
  success_rate: 0.95
  median_error_m: 0.0024933587246580994
  eval_wall_s: 1.2
  load_avg_1min: 3.17
- steps: 8750
  wall_s: 215.0
  success_rate: 1.0
  median_error_m: 0.0015105624370265389
  eval_wall_s: 0.4
  load_avg_1min: 2.95
lr_after:
- 5000
- 0.0003
steps_per_s: 40.7
held_out:
  success_rate: 1.0
  median_error_m: 0.0018763548637030065
