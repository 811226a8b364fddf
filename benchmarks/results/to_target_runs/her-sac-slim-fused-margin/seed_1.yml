task: position
algo: sac
arm: her-sac-slim-fused-margin
seed: 1
conf_file: zoo_configs/recipes/her/sac.yml
hyper_overrides:
  replay_buffer_class: tasks.policies.her_buffer.SlimHerReplayBuffer
  policy_kwargs: dict(net_arch=[256, 256], optimizer_kwargs=dict(fused=True))
env_overrides: {}
protocol: 2
eval_every: 1250
target: success >= 95% and median final distance <= 2 mm on check seeds 3000-3019,
  then scored on held-out seeds 1000-1019
steps: 17500
wall_s: 401.0
to_target: null
evaluations:
- steps: 1250
  wall_s: 6.3
  success_rate: 0.0
  median_error_m: 0.11440390825024951
  eval_wall_s: 6.2
  load_avg_1min: 2.03
- steps: 2500
  wall_s: 30.7
  success_rate: 0.0
  median_error_m: 0.020168481148139926
  eval_wall_s: 6.3
  load_avg_1min: 2.02
- steps: 3750
  wall_s: 54.3
  success_rate: 0.25
  median_error_m: 0.006837295530998563
  eval_wall_s: 5.6
  load_avg_1min: 2.08
- steps: 5000
  wall_s: 80.1
  success_rate: 0.65
  median_error_m: 0.0036585028458912773
  eval_wall_s: 3.2
  load_avg_1min: 2.05
- steps: 6250
  wall_s: 105.6
  success_rate: 0.9
  median_error_m: 0.0026007113066742558
  eval_wall_s: 1.3
  load_avg_1min: 2.03
- steps: 7500
  wall_s: 130.6
  success_rate: 1.0
  median_error_m: 0.002548965832170587
  eval_wall_s: 0.4
  load_avg_1min: 2.02
- steps: 8750
  wall_s: 154.3
  success_rate: 0.95
  median_error_m: 0.002402159765460205
  eval_wall_s: 0.7
  load_avg_1min: 2.01
- steps: 10000
  wall_s: 183.2
  success_rate: 0.95
  median_error_m: 0.0019277814968542682
  eval_wall_s: 0.7
  load_avg_1min: 2.01
- steps: 11250
  wall_s: 217.2
  success_rate: 0.95
  median_error_m: 0.001841496603071983
  eval_wall_s: 1.0
  load_avg_1min: 2.4
- steps: 12500
  wall_s: 254.8
  success_rate: 1.0
  median_error_m: 0.0020117423728898895
  eval_wall_s: 0.6
  load_avg_1min: 2.72
- steps: 13750
  wall_s: 282.9
  success_rate: 1.0
  median_error_m: 0.001707755905658679
  eval_wall_s: 0.4
  load_avg_1min: 2.56
- steps: 15000
  wall_s: 321.2
  success_rate: 1.0
  median_error_m: 0.0017825054055564515
  eval_wall_s: 1.0
  load_avg_1min: 2.91
- steps: 16250
  wall_s: 361.4
  success_rate: 1.0
  median_error_m: 0.0017184574953423722
  eval_wall_s: 0.6
  load_avg_1min: 2.96
- steps: 17500
  wall_s: 401.0
  success_rate: 1.0
  median_error_m: 0.0017869364307074817
  eval_wall_s: 0.7
  load_avg_1min: 2.98
check_target:
- 1.0
- 0.0015
steps_per_s: 43.6
