task: position
algo: sac
arm: her-sac-w64-slim-lr1e3
seed: 2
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
steps: 12500
wall_s: 208.6
to_target:
  steps: 12500
  wall_s: 208.6
evaluations:
- steps: 1250
  wall_s: 4.8
  success_rate: 0.0
  median_error_m: 0.10776628572148267
  eval_wall_s: 6.9
  load_avg_1min: 2.27
- steps: 2500
  wall_s: 21.3
  success_rate: 0.0
  median_error_m: 0.0630846899524524
  eval_wall_s: 8.2
  load_avg_1min: 2.1
- steps: 3750
  wall_s: 45.0
  success_rate: 0.1
  median_error_m: 0.01882263828253422
  eval_wall_s: 7.4
  load_avg_1min: 2.2
- steps: 5000
  wall_s: 64.9
  success_rate: 0.9
  median_error_m: 0.0024088659479754738
  eval_wall_s: 1.1
  load_avg_1min: 2.13
- steps: 6250
  wall_s: 93.3
  success_rate: 0.95
  median_error_m: 0.0020518712856685663
  eval_wall_s: 0.8
  load_avg_1min: 2.32
- steps: 7500
  wall_s: 113.0
  success_rate: 1.0
  median_error_m: 0.002031384548728584
  eval_wall_s: 0.6
  load_avg_1min: 2.3
- steps: 8750
  wall_s: 132.1
  success_rate: 0.6
  median_error_m: 0.004986418167034759
  eval_wall_s: 3.4
  load_avg_1min: 2.21
- steps: 10000
  wall_s: 152.8
  success_rate: 1.0
  median_error_m: 0.004965541625905295
  eval_wall_s: 0.9
  load_avg_1min: 1.92
- steps: 11250
  wall_s: 177.3
  success_rate: 1.0
  median_error_m: 0.002301831269094993
  eval_wall_s: 0.6
  load_avg_1min: 2.04
- steps: 12500
  wall_s: 208.6
  success_rate: 1.0
  median_error_m: 0.0018869993410969973
  eval_wall_s: 0.6
  load_avg_1min: 2.42
steps_per_s: 59.9
held_out:
  success_rate: 1.0
  median_error_m: 0.0016402889195094217
