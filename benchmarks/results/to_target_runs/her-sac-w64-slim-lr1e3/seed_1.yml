task: position
algo: sac
arm: her-sac-w64-slim-lr1e3
seed: 1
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
wall_s: 615.8
to_target: null
evaluations:
- steps: 1250
  wall_s: 4.7
  success_rate: 0.0
  median_error_m: 0.0902677196054904
  eval_wall_s: 6.4
  load_avg_1min: 1.33
- steps: 2500
  wall_s: 23.6
  success_rate: 0.0
  median_error_m: 0.018702750977112076
  eval_wall_s: 6.3
  load_avg_1min: 1.22
- steps: 3750
  wall_s: 41.3
  success_rate: 0.15
  median_error_m: 0.008338252760227404
  eval_wall_s: 5.4
  load_avg_1min: 1.14
- steps: 5000
  wall_s: 58.4
  success_rate: 0.85
  median_error_m: 0.00252813989939787
  eval_wall_s: 1.2
  load_avg_1min: 1.11
- steps: 6250
  wall_s: 76.7
  success_rate: 0.9
  median_error_m: 0.002297725004082831
  eval_wall_s: 1.0
  load_avg_1min: 1.08
- steps: 7500
  wall_s: 96.3
  success_rate: 0.9
  median_error_m: 0.003425806166842859
  eval_wall_s: 1.2
  load_avg_1min: 1.2
- steps: 8750
  wall_s: 124.4
  success_rate: 0.9
  median_error_m: 0.004926180422744722
  eval_wall_s: 1.7
  load_avg_1min: 1.88
- steps: 10000
  wall_s: 144.6
  success_rate: 0.55
  median_error_m: 0.00499733385738739
  eval_wall_s: 3.3
  load_avg_1min: 1.58
- steps: 11250
  wall_s: 164.8
  success_rate: 0.65
  median_error_m: 0.004500242344875347
  eval_wall_s: 2.7
  load_avg_1min: 1.44
- steps: 12500
  wall_s: 189.5
  success_rate: 0.75
  median_error_m: 0.003870104646812107
  eval_wall_s: 2.1
  load_avg_1min: 1.75
- steps: 13750
  wall_s: 207.1
  success_rate: 0.9
  median_error_m: 0.003785149893071802
  eval_wall_s: 1.0
  load_avg_1min: 1.82
- steps: 15000
  wall_s: 227.3
  success_rate: 0.85
  median_error_m: 0.0021620738017691377
  eval_wall_s: 2.7
  load_avg_1min: 1.89
- steps: 16250
  wall_s: 251.4
  success_rate: 0.75
  median_error_m: 0.002833309721411008
  eval_wall_s: 3.5
  load_avg_1min: 1.77
- steps: 17500
  wall_s: 277.0
  success_rate: 0.9
  median_error_m: 0.0029214029112385803
  eval_wall_s: 1.2
  load_avg_1min: 1.98
- steps: 18750
  wall_s: 306.5
  success_rate: 0.8
  median_error_m: 0.003396801127736066
  eval_wall_s: 2.7
  load_avg_1min: 2.27
- steps: 20000
  wall_s: 338.7
  success_rate: 0.75
  median_error_m: 0.00416571427103499
  eval_wall_s: 3.5
  load_avg_1min: 2.63
- steps: 21250
  wall_s: 366.8
  success_rate: 0.85
  median_error_m: 0.0036430270033225446
  eval_wall_s: 2.6
  load_avg_1min: 2.66
- steps: 22500
  wall_s: 410.7
  success_rate: 0.75
  median_error_m: 0.003426302555077191
  eval_wall_s: 5.5
  load_avg_1min: 2.9
- steps: 23750
  wall_s: 449.6
  success_rate: 0.9
  median_error_m: 0.0031579523600491987
  eval_wall_s: 2.1
  load_avg_1min: 2.9
- steps: 25000
  wall_s: 488.0
  success_rate: 0.75
  median_error_m: 0.0024095338582095296
  eval_wall_s: 3.8
  load_avg_1min: 2.96
- steps: 26250
  wall_s: 523.0
  success_rate: 0.85
  median_error_m: 0.0025197130875407917
  eval_wall_s: 4.9
  load_avg_1min: 2.56
- steps: 27500
  wall_s: 553.6
  success_rate: 0.75
  median_error_m: 0.003454089742002217
  eval_wall_s: 2.2
  load_avg_1min: 2.41
- steps: 28750
  wall_s: 588.9
  success_rate: 0.8
  median_error_m: 0.003925777199003343
  eval_wall_s: 3.4
  load_avg_1min: 2.5
- steps: 30000
  wall_s: 615.8
  success_rate: 0.65
  median_error_m: 0.003930861897315848
  eval_wall_s: 3.8
  load_avg_1min: 2.37
steps_per_s: 48.7
