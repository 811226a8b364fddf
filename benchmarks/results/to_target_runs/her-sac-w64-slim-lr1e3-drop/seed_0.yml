task: position
algo: sac
arm: her-sac-w64-slim-lr1e3-drop
seed: 0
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
wall_s: 83.1
to_target:
  steps: 7500
  wall_s: 83.1
evaluations:
- steps: 1250
  wall_s: 4.9
  success_rate: 0.0
  median_error_m: 0.13585414621717462
  eval_wall_s: 6.2
  load_avg_1min: 1.41
- steps: 2500
  wall_s: 18.8
  success_rate: 0.1
  median_error_m: 0.012510334495306474
  eval_wall_s: 5.7
  load_avg_1min: 1.58
- steps: 3750
  wall_s: 35.8
  success_rate: 0.35
  median_error_m: 0.007108210426011376
  eval_wall_s: 4.5
  load_avg_1min: 1.7
- steps: 5000
  wall_s: 51.4
  success_rate: 0.75
  median_error_m: 0.00453858511159262
  eval_wall_s: 1.8
  load_avg_1min: 1.78
- steps: 6250
  wall_s: 68.3
  success_rate: 0.7
  median_error_m: 0.004068012018862055
  eval_wall_s: 2.5
  load_avg_1min: 1.85
- steps: 7500
  wall_s: 83.1
  success_rate: 0.95
  median_error_m: 0.0019068802669191826
  eval_wall_s: 0.7
  load_avg_1min: 1.88
lr_after:
- 5000
- 0.0003
steps_per_s: 90.3
held_out:
  success_rate: 0.95
  median_error_m: 0.0025366571152687324
