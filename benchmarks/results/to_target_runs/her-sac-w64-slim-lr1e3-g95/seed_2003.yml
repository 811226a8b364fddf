task: position
algo: sac
arm: her-sac-w64-slim-lr1e3-g95
seed: 2003
conf_file: zoo_configs/recipes/her/sac.yml
hyper_overrides:
  policy_kwargs: dict(net_arch=[64, 64])
  replay_buffer_class: tasks.policies.her_buffer.SlimHerReplayBuffer
  learning_rate: 0.001
  gamma: 0.95
env_overrides: {}
protocol: 2
eval_every: 1250
target: success >= 95% and median final distance <= 2 mm on check seeds 3000-3019,
  then scored on held-out seeds 1000-1019
steps: 30000
wall_s: 905.2
to_target: null
evaluations:
- steps: 1250
  wall_s: 11.9
  success_rate: 0.0
  median_error_m: 0.1326893184729535
  eval_wall_s: 23.3
  load_avg_1min: 4.21
- steps: 2500
  wall_s: 54.8
  success_rate: 0.0
  median_error_m: 0.0380996525436008
  eval_wall_s: 21.2
  load_avg_1min: 4.07
- steps: 3750
  wall_s: 104.0
  success_rate: 0.25
  median_error_m: 0.0056623758929330486
  eval_wall_s: 12.2
  load_avg_1min: 4.31
- steps: 5000
  wall_s: 147.7
  success_rate: 0.7
  median_error_m: 0.003274806060174499
  eval_wall_s: 7.1
  load_avg_1min: 4.29
- steps: 6250
  wall_s: 197.7
  success_rate: 0.9
  median_error_m: 0.0032429931063023467
  eval_wall_s: 3.0
  load_avg_1min: 4.3
- steps: 7500
  wall_s: 244.0
  success_rate: 0.8
  median_error_m: 0.004505963203788599
  eval_wall_s: 5.9
  load_avg_1min: 4.12
- steps: 8750
  wall_s: 300.7
  success_rate: 0.9
  median_error_m: 0.004978816728242307
  eval_wall_s: 8.1
  load_avg_1min: 4.04
- steps: 10000
  wall_s: 351.6
  success_rate: 0.85
  median_error_m: 0.0028160671824057396
  eval_wall_s: 4.2
  load_avg_1min: 4.32
- steps: 11250
  wall_s: 391.4
  success_rate: 0.95
  median_error_m: 0.0020587776426552445
  eval_wall_s: 2.3
  load_avg_1min: 4.21
- steps: 12500
  wall_s: 445.0
  success_rate: 0.9
  median_error_m: 0.003414894230293077
  eval_wall_s: 3.9
  load_avg_1min: 4.36
- steps: 13750
  wall_s: 484.0
  success_rate: 0.95
  median_error_m: 0.0037132781941725253
  eval_wall_s: 1.4
  load_avg_1min: 3.85
- steps: 15000
  wall_s: 524.0
  success_rate: 0.95
  median_error_m: 0.0036336011691735373
  eval_wall_s: 1.9
  load_avg_1min: 3.32
- steps: 16250
  wall_s: 559.9
  success_rate: 0.9
  median_error_m: 0.0036625697463859123
  eval_wall_s: 2.1
  load_avg_1min: 3.17
- steps: 17500
  wall_s: 601.9
  success_rate: 0.9
  median_error_m: 0.003939463790917259
  eval_wall_s: 2.2
  load_avg_1min: 3.37
- steps: 18750
  wall_s: 634.3
  success_rate: 0.8
  median_error_m: 0.002863043406115273
  eval_wall_s: 3.4
  load_avg_1min: 3.21
- steps: 20000
  wall_s: 675.3
  success_rate: 0.95
  median_error_m: 0.0031291270768926223
  eval_wall_s: 1.8
  load_avg_1min: 3.42
- steps: 21250
  wall_s: 708.7
  success_rate: 0.9
  median_error_m: 0.003176706547041132
  eval_wall_s: 2.2
  load_avg_1min: 3.21
- steps: 22500
  wall_s: 739.4
  success_rate: 0.9
  median_error_m: 0.0038226506825532465
  eval_wall_s: 1.7
  load_avg_1min: 3.13
- steps: 23750
  wall_s: 767.2
  success_rate: 1.0
  median_error_m: 0.0040917437702865985
  eval_wall_s: 0.5
  load_avg_1min: 2.92
- steps: 25000
  wall_s: 790.1
  success_rate: 0.85
  median_error_m: 0.0034736446974080928
  eval_wall_s: 1.9
  load_avg_1min: 2.45
- steps: 26250
  wall_s: 817.6
  success_rate: 0.85
  median_error_m: 0.004276565524471787
  eval_wall_s: 2.1
  load_avg_1min: 1.88
- steps: 27500
  wall_s: 840.5
  success_rate: 0.9
  median_error_m: 0.0040312455228198735
  eval_wall_s: 1.1
  load_avg_1min: 1.81
- steps: 28750
  wall_s: 868.1
  success_rate: 0.8
  median_error_m: 0.004325441168654166
  eval_wall_s: 4.9
  load_avg_1min: 2.23
- steps: 30000
  wall_s: 905.2
  success_rate: 0.8
  median_error_m: 0.004144681423163965
  eval_wall_s: 3.3
  load_avg_1min: 2.8
steps_per_s: 33.1
