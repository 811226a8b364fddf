task: position
algo: sac
arm: her-sac-w64-slim-lr1e3-drop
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
steps: 30000
wall_s: 406.8
to_target: null
evaluations:
- steps: 1250
  wall_s: 3.9
  success_rate: 0.0
  median_error_m: 0.10776628572148267
  eval_wall_s: 6.0
  load_avg_1min: 1.98
- steps: 2500
  wall_s: 17.8
  success_rate: 0.0
  median_error_m: 0.0630846899524524
  eval_wall_s: 6.4
  load_avg_1min: 1.99
- steps: 3750
  wall_s: 30.4
  success_rate: 0.1
  median_error_m: 0.01882263828253422
  eval_wall_s: 5.7
  load_avg_1min: 1.99
- steps: 5000
  wall_s: 45.0
  success_rate: 0.9
  median_error_m: 0.0024088659479754738
  eval_wall_s: 0.9
  load_avg_1min: 2.0
- steps: 6250
  wall_s: 60.0
  success_rate: 1.0
  median_error_m: 0.00221501433416228
  eval_wall_s: 0.4
  load_avg_1min: 2.0
- steps: 7500
  wall_s: 74.9
  success_rate: 1.0
  median_error_m: 0.0027013309280624785
  eval_wall_s: 0.4
  load_avg_1min: 2.0
- steps: 8750
  wall_s: 89.1
  success_rate: 1.0
  median_error_m: 0.002329662405521879
  eval_wall_s: 0.5
  load_avg_1min: 2.0
- steps: 10000
  wall_s: 104.8
  success_rate: 1.0
  median_error_m: 0.0026975848208257774
  eval_wall_s: 0.5
  load_avg_1min: 2.0
- steps: 11250
  wall_s: 120.2
  success_rate: 1.0
  median_error_m: 0.003252847006177794
  eval_wall_s: 0.5
  load_avg_1min: 2.0
- steps: 12500
  wall_s: 135.6
  success_rate: 1.0
  median_error_m: 0.002686605706075129
  eval_wall_s: 0.5
  load_avg_1min: 2.0
- steps: 13750
  wall_s: 152.0
  success_rate: 1.0
  median_error_m: 0.003111859982422893
  eval_wall_s: 0.5
  load_avg_1min: 2.0
- steps: 15000
  wall_s: 170.4
  success_rate: 1.0
  median_error_m: 0.002297319947833351
  eval_wall_s: 0.5
  load_avg_1min: 2.0
- steps: 16250
  wall_s: 189.0
  success_rate: 1.0
  median_error_m: 0.0028702085314990227
  eval_wall_s: 0.5
  load_avg_1min: 2.0
- steps: 17500
  wall_s: 207.2
  success_rate: 0.9
  median_error_m: 0.00338231472888903
  eval_wall_s: 1.1
  load_avg_1min: 2.0
- steps: 18750
  wall_s: 226.0
  success_rate: 1.0
  median_error_m: 0.0037298590773569024
  eval_wall_s: 0.5
  load_avg_1min: 2.0
- steps: 20000
  wall_s: 245.6
  success_rate: 0.95
  median_error_m: 0.003094612157427421
  eval_wall_s: 0.7
  load_avg_1min: 2.0
- steps: 21250
  wall_s: 265.9
  success_rate: 1.0
  median_error_m: 0.0036924459936360566
  eval_wall_s: 0.4
  load_avg_1min: 2.0
- steps: 22500
  wall_s: 283.8
  success_rate: 0.8
  median_error_m: 0.00483422033583189
  eval_wall_s: 1.9
  load_avg_1min: 2.0
- steps: 23750
  wall_s: 302.2
  success_rate: 0.95
  median_error_m: 0.0049327328882170455
  eval_wall_s: 0.9
  load_avg_1min: 2.0
- steps: 25000
  wall_s: 322.3
  success_rate: 0.8
  median_error_m: 0.004979302981408282
  eval_wall_s: 2.0
  load_avg_1min: 2.0
- steps: 26250
  wall_s: 341.9
  success_rate: 0.8
  median_error_m: 0.004971382364159628
  eval_wall_s: 1.9
  load_avg_1min: 2.0
- steps: 27500
  wall_s: 360.9
  success_rate: 0.95
  median_error_m: 0.004949990707348499
  eval_wall_s: 1.2
  load_avg_1min: 2.0
- steps: 28750
  wall_s: 384.8
  success_rate: 0.95
  median_error_m: 0.004950665195323173
  eval_wall_s: 1.7
  load_avg_1min: 2.0
- steps: 30000
  wall_s: 406.8
  success_rate: 0.95
  median_error_m: 0.004955653597475096
  eval_wall_s: 1.2
  load_avg_1min: 2.07
lr_after:
- 5000
- 0.0003
steps_per_s: 73.7
