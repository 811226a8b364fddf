task: position
algo: sac
arm: her-sac-w64-slim-fused-margin-utd0.5
seed: 1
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
steps: 30000
wall_s: 152.0
to_target: null
evaluations:
- steps: 1250
  wall_s: 2.2
  success_rate: 0.0
  median_error_m: 0.10192427595506232
  eval_wall_s: 6.1
  load_avg_1min: 2.46
- steps: 2500
  wall_s: 9.0
  success_rate: 0.0
  median_error_m: 0.042121753024962294
  eval_wall_s: 6.1
  load_avg_1min: 2.39
- steps: 3750
  wall_s: 15.0
  success_rate: 0.05
  median_error_m: 0.03684494161966459
  eval_wall_s: 5.7
  load_avg_1min: 2.3
- steps: 5000
  wall_s: 21.4
  success_rate: 0.05
  median_error_m: 0.0429629012047483
  eval_wall_s: 5.9
  load_avg_1min: 2.26
- steps: 6250
  wall_s: 27.2
  success_rate: 0.05
  median_error_m: 0.02747287203302693
  eval_wall_s: 5.6
  load_avg_1min: 2.2
- steps: 7500
  wall_s: 33.0
  success_rate: 0.1
  median_error_m: 0.009020355175737318
  eval_wall_s: 5.2
  load_avg_1min: 2.17
- steps: 8750
  wall_s: 39.1
  success_rate: 1.0
  median_error_m: 0.0022428651574841196
  eval_wall_s: 0.5
  load_avg_1min: 2.16
- steps: 10000
  wall_s: 45.1
  success_rate: 0.15
  median_error_m: 0.007394472588038168
  eval_wall_s: 5.1
  load_avg_1min: 2.12
- steps: 11250
  wall_s: 50.9
  success_rate: 0.05
  median_error_m: 0.010914071099222353
  eval_wall_s: 5.4
  load_avg_1min: 2.1
- steps: 12500
  wall_s: 56.3
  success_rate: 0.05
  median_error_m: 0.008392287481231248
  eval_wall_s: 5.4
  load_avg_1min: 2.08
- steps: 13750
  wall_s: 61.9
  success_rate: 0.35
  median_error_m: 0.005606643355938669
  eval_wall_s: 3.9
  load_avg_1min: 2.07
- steps: 15000
  wall_s: 69.2
  success_rate: 0.8
  median_error_m: 0.0038323372918585502
  eval_wall_s: 1.4
  load_avg_1min: 2.06
- steps: 16250
  wall_s: 76.8
  success_rate: 0.95
  median_error_m: 0.003250597354327876
  eval_wall_s: 0.7
  load_avg_1min: 2.05
- steps: 17500
  wall_s: 83.9
  success_rate: 1.0
  median_error_m: 0.0024281602643772622
  eval_wall_s: 0.4
  load_avg_1min: 2.05
- steps: 18750
  wall_s: 90.6
  success_rate: 1.0
  median_error_m: 0.002747959170568786
  eval_wall_s: 0.3
  load_avg_1min: 2.04
- steps: 20000
  wall_s: 97.0
  success_rate: 1.0
  median_error_m: 0.0023973312729191724
  eval_wall_s: 0.3
  load_avg_1min: 2.04
- steps: 21250
  wall_s: 104.1
  success_rate: 0.9
  median_error_m: 0.002791207340236237
  eval_wall_s: 0.9
  load_avg_1min: 2.03
- steps: 22500
  wall_s: 110.6
  success_rate: 0.95
  median_error_m: 0.0026124676558202733
  eval_wall_s: 0.6
  load_avg_1min: 2.03
- steps: 23750
  wall_s: 117.4
  success_rate: 1.0
  median_error_m: 0.0025706874473014167
  eval_wall_s: 0.4
  load_avg_1min: 2.02
- steps: 25000
  wall_s: 123.5
  success_rate: 1.0
  median_error_m: 0.002304239563464411
  eval_wall_s: 0.3
  load_avg_1min: 2.02
- steps: 26250
  wall_s: 129.9
  success_rate: 1.0
  median_error_m: 0.0025545082089330467
  eval_wall_s: 0.3
  load_avg_1min: 2.02
- steps: 27500
  wall_s: 136.6
  success_rate: 1.0
  median_error_m: 0.002458722396002209
  eval_wall_s: 0.4
  load_avg_1min: 2.02
- steps: 28750
  wall_s: 144.3
  success_rate: 1.0
  median_error_m: 0.0019841688000043966
  eval_wall_s: 0.4
  load_avg_1min: 2.01
- steps: 30000
  wall_s: 152.0
  success_rate: 1.0
  median_error_m: 0.0018028448256399252
  eval_wall_s: 0.4
  load_avg_1min: 2.01
check_target:
- 1.0
- 0.0015
steps_per_s: 197.3
