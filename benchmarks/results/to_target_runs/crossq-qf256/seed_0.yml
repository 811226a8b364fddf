task: position
algo: crossq
arm: crossq-qf256
seed: 0
conf_file: zoo_configs/crossq.yml
hyper_overrides:
  policy_kwargs: dict(net_arch=dict(pi=[256, 256], qf=[256, 256]))
env_overrides: {}
protocol: 2
eval_every: 2500
target: success >= 95% and median final distance <= 2 mm on check seeds 3000-3019,
  then scored on held-out seeds 1000-1019
steps: 30000
wall_s: 1117.0
to_target:
  steps: 30000
  wall_s: 1117.0
evaluations:
- steps: 2500
  wall_s: 47.5
  success_rate: 0.0
  median_error_m: 0.02160640259350545
  eval_wall_s: 7.6
  load_avg_1min: 1.94
- steps: 5000
  wall_s: 123.4
  success_rate: 0.35
  median_error_m: 0.00738244194710296
  eval_wall_s: 5.4
  load_avg_1min: 2.04
- steps: 7500
  wall_s: 196.2
  success_rate: 0.7
  median_error_m: 0.0030112779456216883
  eval_wall_s: 2.7
  load_avg_1min: 2.01
- steps: 10000
  wall_s: 273.9
  success_rate: 0.9
  median_error_m: 0.0032497393137856613
  eval_wall_s: 1.1
  load_avg_1min: 2.13
- steps: 12500
  wall_s: 347.1
  success_rate: 0.85
  median_error_m: 0.002534315932682631
  eval_wall_s: 1.4
  load_avg_1min: 2.03
- steps: 15000
  wall_s: 421.7
  success_rate: 0.6
  median_error_m: 0.004669547223979559
  eval_wall_s: 3.1
  load_avg_1min: 1.41
- steps: 17500
  wall_s: 499.4
  success_rate: 0.85
  median_error_m: 0.0016612580764024355
  eval_wall_s: 1.4
  load_avg_1min: 1.11
- steps: 20000
  wall_s: 613.4
  success_rate: 0.65
  median_error_m: 0.004059438999409132
  eval_wall_s: 5.0
  load_avg_1min: 2.99
- steps: 22500
  wall_s: 747.4
  success_rate: 1.0
  median_error_m: 0.0025732732492314316
  eval_wall_s: 0.9
  load_avg_1min: 3.25
- steps: 25000
  wall_s: 865.6
  success_rate: 0.8
  median_error_m: 0.0028045244633487804
  eval_wall_s: 4.1
  load_avg_1min: 3.16
- steps: 27500
  wall_s: 991.9
  success_rate: 0.8
  median_error_m: 0.0031914671475263964
  eval_wall_s: 8.2
  load_avg_1min: 3.26
- steps: 30000
  wall_s: 1117.0
  success_rate: 1.0
  median_error_m: 0.0014725306769184934
  eval_wall_s: 1.2
  load_avg_1min: 3.06
steps_per_s: 26.9
held_out:
  success_rate: 0.95
  median_error_m: 0.0019283508188456442
