task: position
algo: sac
arm: her-sac-w64-slim-fused-margin
seed: 0
conf_file: zoo_configs/recipes/her/sac.yml
hyper_overrides:
  replay_buffer_class: tasks.policies.her_buffer.SlimHerReplayBuffer
  policy_kwargs: dict(net_arch=[64, 64], optimizer_kwargs=dict(fused=True))
env_overrides: {}
protocol: 2
eval_every: 1250
target: success >= 95% and median final distance <= 2 mm on check seeds 3000-3019,
  then scored on held-out seeds 1000-1019
steps: 20000
wall_s: 143.7
to_target:
  steps: 20000
  wall_s: 143.7
evaluations:
- steps: 1250
  wall_s: 2.8
  success_rate: 0.0
  median_error_m: 0.10456098768936588
  eval_wall_s: 6.2
  load_avg_1min: 2.3
- steps: 2500
  wall_s: 11.8
  success_rate: 0.0
  median_error_m: 0.06918479883630085
  eval_wall_s: 5.8
  load_avg_1min: 2.24
- steps: 3750
  wall_s: 21.3
  success_rate: 0.0
  median_error_m: 0.03965223685748182
  eval_wall_s: 5.9
  load_avg_1min: 2.26
- steps: 5000
  wall_s: 30.6
  success_rate: 0.0
  median_error_m: 0.01716502036262426
  eval_wall_s: 5.8
  load_avg_1min: 2.21
- steps: 6250
  wall_s: 39.8
  success_rate: 0.55
  median_error_m: 0.004875752904200625
  eval_wall_s: 2.8
  load_avg_1min: 2.16
- steps: 7500
  wall_s: 49.1
  success_rate: 0.6
  median_error_m: 0.0032633666101478413
  eval_wall_s: 2.6
  load_avg_1min: 2.13
- steps: 8750
  wall_s: 58.5
  success_rate: 0.75
  median_error_m: 0.003318812621450222
  eval_wall_s: 1.7
  load_avg_1min: 2.1
- steps: 10000
  wall_s: 67.8
  success_rate: 0.85
  median_error_m: 0.004517112050355255
  eval_wall_s: 1.2
  load_avg_1min: 2.09
- steps: 11250
  wall_s: 77.1
  success_rate: 0.7
  median_error_m: 0.004338150109499499
  eval_wall_s: 2.0
  load_avg_1min: 2.07
- steps: 12500
  wall_s: 86.5
  success_rate: 0.55
  median_error_m: 0.004727494442482777
  eval_wall_s: 2.8
  load_avg_1min: 2.06
- steps: 13750
  wall_s: 95.8
  success_rate: 0.7
  median_error_m: 0.003965092925499177
  eval_wall_s: 2.0
  load_avg_1min: 2.05
- steps: 15000
  wall_s: 105.4
  success_rate: 0.95
  median_error_m: 0.0027270330763342395
  eval_wall_s: 0.6
  load_avg_1min: 2.04
- steps: 16250
  wall_s: 114.9
  success_rate: 0.95
  median_error_m: 0.0021070816151162043
  eval_wall_s: 0.6
  load_avg_1min: 2.03
- steps: 17500
  wall_s: 124.4
  success_rate: 0.95
  median_error_m: 0.0014998902493263988
  eval_wall_s: 0.6
  load_avg_1min: 2.03
- steps: 18750
  wall_s: 133.7
  success_rate: 1.0
  median_error_m: 0.0018150641652364824
  eval_wall_s: 0.3
  load_avg_1min: 2.02
- steps: 20000
  wall_s: 143.7
  success_rate: 1.0
  median_error_m: 0.0014549424263958569
  eval_wall_s: 0.3
  load_avg_1min: 2.02
check_target:
- 1.0
- 0.0015
steps_per_s: 139.2
held_out:
  success_rate: 1.0
  median_error_m: 0.0015040736562371999
