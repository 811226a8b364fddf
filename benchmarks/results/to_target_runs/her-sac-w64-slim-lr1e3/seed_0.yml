task: position
algo: sac
arm: her-sac-w64-slim-lr1e3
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
wall_s: 100.7
to_target:
  steps: 7500
  wall_s: 100.7
evaluations:
- steps: 1250
  wall_s: 4.6
  success_rate: 0.0
  median_error_m: 0.13585414621717462
  eval_wall_s: 7.3
  load_avg_1min: 1.37
- steps: 2500
  wall_s: 22.9
  success_rate: 0.1
  median_error_m: 0.012510334495306474
  eval_wall_s: 6.8
  load_avg_1min: 1.47
- steps: 3750
  wall_s: 41.7
  success_rate: 0.35
  median_error_m: 0.007108210426011376
  eval_wall_s: 4.9
  load_avg_1min: 1.57
- steps: 5000
  wall_s: 61.2
  success_rate: 0.75
  median_error_m: 0.00453858511159262
  eval_wall_s: 2.0
  load_avg_1min: 1.7
- steps: 6250
  wall_s: 80.9
  success_rate: 0.8
  median_error_m: 0.0029025465459037864
  eval_wall_s: 1.7
  load_avg_1min: 1.65
- steps: 7500
  wall_s: 100.7
  success_rate: 1.0
  median_error_m: 0.0014766534670891747
  eval_wall_s: 0.4
  load_avg_1min: 1.46
steps_per_s: 74.5
held_out:
  success_rate: 1.0
  median_error_m: 0.001915841474875057
