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
steps: 30000
wall_s: 640.0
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
- steps: 18750
  wall_s: 426.1
  success_rate: 1.0
  median_error_m: 0.0031559850141536306
  eval_wall_s: 0.4
  load_avg_1min: 2.71
- steps: 20000
  wall_s: 449.3
  success_rate: 1.0
  median_error_m: 0.0022517465274251246
  eval_wall_s: 0.5
  load_avg_1min: 2.46
- steps: 21250
  wall_s: 472.9
  success_rate: 1.0
  median_error_m: 0.0029379724026238115
  eval_wall_s: 0.4
  load_avg_1min: 2.3
- steps: 22500
  wall_s: 496.4
  success_rate: 0.95
  median_error_m: 0.003002074936304804
  eval_wall_s: 0.6
  load_avg_1min: 2.2
- steps: 23750
  wall_s: 520.1
  success_rate: 1.0
  median_error_m: 0.0027648020850338886
  eval_wall_s: 0.4
  load_avg_1min: 2.14
- steps: 25000
  wall_s: 544.0
  success_rate: 0.9
  median_error_m: 0.002884174945993797
  eval_wall_s: 1.0
  load_avg_1min: 2.08
- steps: 26250
  wall_s: 566.8
  success_rate: 0.9
  median_error_m: 0.003782475588717006
  eval_wall_s: 1.0
  load_avg_1min: 2.06
- steps: 27500
  wall_s: 591.5
  success_rate: 0.95
  median_error_m: 0.0045060766064901996
  eval_wall_s: 0.7
  load_avg_1min: 2.04
- steps: 28750
  wall_s: 616.1
  success_rate: 0.75
  median_error_m: 0.004757192939433124
  eval_wall_s: 1.9
  load_avg_1min: 2.02
- steps: 30000
  wall_s: 640.0
  success_rate: 0.75
  median_error_m: 0.004769986924211638
  eval_wall_s: 2.0
  load_avg_1min: 2.01
check_target:
- 1.0
- 0.0015
steps_per_s: 46.9
