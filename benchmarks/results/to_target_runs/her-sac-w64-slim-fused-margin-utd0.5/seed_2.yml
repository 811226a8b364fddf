task: position
algo: sac
arm: her-sac-w64-slim-fused-margin-utd0.5
seed: 2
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
steps: 17500
wall_s: 89.2
to_target:
  steps: 17500
  wall_s: 89.2
evaluations:
- steps: 1250
  wall_s: 2.5
  success_rate: 0.0
  median_error_m: 0.10939229738150619
  eval_wall_s: 6.1
  load_avg_1min: 2.01
- steps: 2500
  wall_s: 8.7
  success_rate: 0.0
  median_error_m: 0.1048024413584584
  eval_wall_s: 6.0
  load_avg_1min: 2.0
- steps: 3750
  wall_s: 15.2
  success_rate: 0.0
  median_error_m: 0.09587862655725903
  eval_wall_s: 5.9
  load_avg_1min: 2.0
- steps: 5000
  wall_s: 21.2
  success_rate: 0.0
  median_error_m: 0.055427020470336014
  eval_wall_s: 5.9
  load_avg_1min: 2.0
- steps: 6250
  wall_s: 27.3
  success_rate: 0.0
  median_error_m: 0.034901621838160465
  eval_wall_s: 5.9
  load_avg_1min: 2.0
- steps: 7500
  wall_s: 33.4
  success_rate: 0.0
  median_error_m: 0.021541115363784592
  eval_wall_s: 6.1
  load_avg_1min: 2.0
- steps: 8750
  wall_s: 40.6
  success_rate: 0.05
  median_error_m: 0.010933346690546507
  eval_wall_s: 5.6
  load_avg_1min: 2.0
- steps: 10000
  wall_s: 47.3
  success_rate: 0.7
  median_error_m: 0.004639657236707136
  eval_wall_s: 2.0
  load_avg_1min: 2.07
- steps: 11250
  wall_s: 54.2
  success_rate: 0.85
  median_error_m: 0.0023155827023860565
  eval_wall_s: 1.2
  load_avg_1min: 2.06
- steps: 12500
  wall_s: 60.7
  success_rate: 0.8
  median_error_m: 0.002287124590312309
  eval_wall_s: 1.8
  load_avg_1min: 2.05
- steps: 13750
  wall_s: 67.8
  success_rate: 0.9
  median_error_m: 0.002025844691199193
  eval_wall_s: 1.0
  load_avg_1min: 2.05
- steps: 15000
  wall_s: 74.9
  success_rate: 0.95
  median_error_m: 0.0009007771559358945
  eval_wall_s: 0.6
  load_avg_1min: 2.04
- steps: 16250
  wall_s: 81.4
  success_rate: 1.0
  median_error_m: 0.0015420912662561475
  eval_wall_s: 0.4
  load_avg_1min: 2.03
- steps: 17500
  wall_s: 89.2
  success_rate: 1.0
  median_error_m: 0.0007695967727627066
  eval_wall_s: 0.5
  load_avg_1min: 2.11
check_target:
- 1.0
- 0.0015
steps_per_s: 196.2
held_out:
  success_rate: 1.0
  median_error_m: 0.0008282810373891704
