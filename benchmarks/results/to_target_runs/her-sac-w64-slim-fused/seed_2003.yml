task: position
algo: sac
arm: her-sac-w64-slim-fused
seed: 2003
conf_file: zoo_configs/recipes/her/sac.yml
hyper_overrides:
  replay_buffer_class: tasks.policies.her_buffer.SlimHerReplayBuffer
  policy_kwargs: dict(net_arch=[64, 64], optimizer_kwargs=dict(fused=True))
env_overrides: {}
protocol: 2
eval_every: 1250
target: success >= 95% and median final distance <= 2 mm on check seeds 3000-3019,
  then scored on held-out seeds 1000-1019
steps: 25000
wall_s: 193.2
to_target:
  steps: 15000
  wall_s: 113.8
evaluations:
- steps: 1250
  wall_s: 3.8
  success_rate: 0.0
  median_error_m: 0.12870210202280818
  eval_wall_s: 5.7
  load_avg_1min: 1.52
  validation:
    success_rate: 0.0
    median_error_m: 0.12539948809490586
- steps: 2500
  wall_s: 13.1
  success_rate: 0.0
  median_error_m: 0.10615119325442399
  eval_wall_s: 5.8
  load_avg_1min: 1.66
  validation:
    success_rate: 0.0
    median_error_m: 0.10388733160798527
- steps: 3750
  wall_s: 23.6
  success_rate: 0.05
  median_error_m: 0.027652899460825532
  eval_wall_s: 5.5
  load_avg_1min: 1.78
  validation:
    success_rate: 0.2
    median_error_m: 0.03545110009529503
- steps: 5000
  wall_s: 33.6
  success_rate: 0.05
  median_error_m: 0.011523863388535685
  eval_wall_s: 5.5
  load_avg_1min: 1.84
  validation:
    success_rate: 0.05
    median_error_m: 0.012484247666107052
- steps: 6250
  wall_s: 43.3
  success_rate: 0.45
  median_error_m: 0.005720441616036109
  eval_wall_s: 3.4
  load_avg_1min: 1.89
  validation:
    success_rate: 0.45
    median_error_m: 0.006316559913836315
- steps: 7500
  wall_s: 53.1
  success_rate: 0.95
  median_error_m: 0.002937576223023631
  eval_wall_s: 0.6
  load_avg_1min: 1.91
  validation:
    success_rate: 0.95
    median_error_m: 0.0037938091937947584
- steps: 8750
  wall_s: 62.6
  success_rate: 1.0
  median_error_m: 0.0035791737184870274
  eval_wall_s: 0.3
  load_avg_1min: 1.93
  validation:
    success_rate: 1.0
    median_error_m: 0.0036169687852080114
- steps: 10000
  wall_s: 72.5
  success_rate: 0.95
  median_error_m: 0.002630978048583192
  eval_wall_s: 0.6
  load_avg_1min: 1.94
  validation:
    success_rate: 0.95
    median_error_m: 0.0026524304549496967
- steps: 11250
  wall_s: 82.8
  success_rate: 0.95
  median_error_m: 0.0024785758998297617
  eval_wall_s: 0.6
  load_avg_1min: 1.95
  validation:
    success_rate: 0.95
    median_error_m: 0.0029067092877124888
- steps: 12500
  wall_s: 93.2
  success_rate: 0.9
  median_error_m: 0.0023876256343088676
  eval_wall_s: 0.9
  load_avg_1min: 1.96
  validation:
    success_rate: 0.8
    median_error_m: 0.0027307630297090536
- steps: 13750
  wall_s: 103.2
  success_rate: 0.9
  median_error_m: 0.0017726490352401505
  eval_wall_s: 0.8
  load_avg_1min: 1.97
  validation:
    success_rate: 0.9
    median_error_m: 0.0020978279924358453
- steps: 15000
  wall_s: 113.8
  success_rate: 1.0
  median_error_m: 0.0007716646730312576
  eval_wall_s: 0.3
  load_avg_1min: 1.98
  validation:
    success_rate: 1.0
    median_error_m: 0.0013355887237975314
- steps: 16250
  wall_s: 123.5
  success_rate: 1.0
  median_error_m: 0.0006516423679908978
  eval_wall_s: 0.3
  load_avg_1min: 1.98
  validation:
    success_rate: 1.0
    median_error_m: 0.0008891524998831072
- steps: 17500
  wall_s: 133.8
  success_rate: 1.0
  median_error_m: 0.0007807723861250182
  eval_wall_s: 0.3
  load_avg_1min: 1.98
  validation:
    success_rate: 1.0
    median_error_m: 0.0009095880407408186
- steps: 18750
  wall_s: 144.0
  success_rate: 1.0
  median_error_m: 0.0007237803642013839
  eval_wall_s: 0.3
  load_avg_1min: 1.99
  validation:
    success_rate: 1.0
    median_error_m: 0.0008971539501819513
- steps: 20000
  wall_s: 154.1
  success_rate: 1.0
  median_error_m: 0.000726378863133218
  eval_wall_s: 0.3
  load_avg_1min: 1.99
  validation:
    success_rate: 1.0
    median_error_m: 0.0009874236676141396
- steps: 21250
  wall_s: 164.0
  success_rate: 1.0
  median_error_m: 0.0005620411074135476
  eval_wall_s: 0.3
  load_avg_1min: 1.99
  validation:
    success_rate: 1.0
    median_error_m: 0.0009474163601697182
- steps: 22500
  wall_s: 173.7
  success_rate: 1.0
  median_error_m: 0.0005070507255529309
  eval_wall_s: 0.3
  load_avg_1min: 1.99
  validation:
    success_rate: 1.0
    median_error_m: 0.0009028509928426811
- steps: 23750
  wall_s: 183.7
  success_rate: 1.0
  median_error_m: 0.0005484383576672804
  eval_wall_s: 0.3
  load_avg_1min: 2.0
  validation:
    success_rate: 1.0
    median_error_m: 0.0006392336629963313
- steps: 25000
  wall_s: 193.2
  success_rate: 1.0
  median_error_m: 0.0004496051556071159
  eval_wall_s: 0.3
  load_avg_1min: 2.0
  validation:
    success_rate: 1.0
    median_error_m: 0.0007440132825575536
steps_per_s: 129.4
held_out:
  success_rate: 1.0
  median_error_m: 0.0011751850052210784
