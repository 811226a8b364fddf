task: position
algo: sac
arm: her-sac-w64-slim-fused-margin-utd0.5
seed: 0
conf_file: zoo_configs/recipes/her/sac.yml
hyper_overrides:
  replay_buffer_class: tasks.policies.her_buffer.SlimHerReplayBuffer
  policy_kwargs: dict(net_arch=[64, 64], optimizer_kwargs=dict(fused=True))
  train_freq: 2
  gradient_steps: 1
env_overrides: {}
protocol: 2
eval_every: 1250
target: success >= 95% and median final distance <= 2 mm on check seeds 3000-3019,
  then scored on held-out seeds 1000-1019
steps: 18750
wall_s: 129.3
to_target:
  steps: 18750
  wall_s: 129.3
evaluations:
- steps: 1250
  wall_s: 3.7
  success_rate: 0.0
  median_error_m: 0.11735385996095361
  eval_wall_s: 9.9
  load_avg_1min: 2.7
- steps: 2500
  wall_s: 14.2
  success_rate: 0.0
  median_error_m: 0.09883539333102287
  eval_wall_s: 7.2
  load_avg_1min: 2.69
- steps: 3750
  wall_s: 20.0
  success_rate: 0.0
  median_error_m: 0.07408656786952718
  eval_wall_s: 6.7
  load_avg_1min: 2.61
- steps: 5000
  wall_s: 26.8
  success_rate: 0.0
  median_error_m: 0.03804958542046469
  eval_wall_s: 6.7
  load_avg_1min: 2.48
- steps: 6250
  wall_s: 36.8
  success_rate: 0.0
  median_error_m: 0.02430269273180915
  eval_wall_s: 9.5
  load_avg_1min: 2.71
- steps: 7500
  wall_s: 52.8
  success_rate: 0.0
  median_error_m: 0.017066217582482925
  eval_wall_s: 10.4
  load_avg_1min: 2.93
- steps: 8750
  wall_s: 63.1
  success_rate: 0.0
  median_error_m: 0.012369170559367466
  eval_wall_s: 10.1
  load_avg_1min: 2.95
- steps: 10000
  wall_s: 74.7
  success_rate: 0.1
  median_error_m: 0.007383406309690367
  eval_wall_s: 8.7
  load_avg_1min: 2.96
- steps: 11250
  wall_s: 85.2
  success_rate: 0.9
  median_error_m: 0.0037868391381478492
  eval_wall_s: 1.4
  load_avg_1min: 2.97
- steps: 12500
  wall_s: 94.7
  success_rate: 1.0
  median_error_m: 0.0023897606438929163
  eval_wall_s: 0.6
  load_avg_1min: 2.98
- steps: 13750
  wall_s: 103.4
  success_rate: 1.0
  median_error_m: 0.0017818471090822
  eval_wall_s: 0.4
  load_avg_1min: 2.9
- steps: 15000
  wall_s: 111.1
  success_rate: 0.85
  median_error_m: 0.0024036164464094657
  eval_wall_s: 1.2
  load_avg_1min: 2.84
- steps: 16250
  wall_s: 117.2
  success_rate: 1.0
  median_error_m: 0.002615962856949261
  eval_wall_s: 0.5
  load_avg_1min: 2.77
- steps: 17500
  wall_s: 123.5
  success_rate: 1.0
  median_error_m: 0.0020856882251140537
  eval_wall_s: 0.4
  load_avg_1min: 2.65
- steps: 18750
  wall_s: 129.3
  success_rate: 1.0
  median_error_m: 0.0007503031781288113
  eval_wall_s: 0.3
  load_avg_1min: 2.6
check_target:
- 1.0
- 0.0015
steps_per_s: 145.0
held_out:
  success_rate: 1.0
  median_error_m: 0.0010000579586198946
