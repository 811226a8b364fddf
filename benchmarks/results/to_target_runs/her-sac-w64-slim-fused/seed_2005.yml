task: position
algo: sac
arm: her-sac-w64-slim-fused
seed: 2005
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
wall_s: 252.0
to_target:
  steps: 13750
  wall_s: 114.0
evaluations:
- steps: 1250
  wall_s: 2.8
  success_rate: 0.0
  median_error_m: 0.13722320379418176
  eval_wall_s: 5.7
  load_avg_1min: 2.06
  validation:
    success_rate: 0.0
    median_error_m: 0.15191791366360652
- steps: 2500
  wall_s: 11.9
  success_rate: 0.0
  median_error_m: 0.054353469310585455
  eval_wall_s: 5.8
  load_avg_1min: 2.05
  validation:
    success_rate: 0.05
    median_error_m: 0.04367886653054842
- steps: 3750
  wall_s: 21.2
  success_rate: 0.0
  median_error_m: 0.035690017602729274
  eval_wall_s: 5.7
  load_avg_1min: 2.03
  validation:
    success_rate: 0.0
    median_error_m: 0.03823014242306486
- steps: 5000
  wall_s: 30.3
  success_rate: 0.0
  median_error_m: 0.027766735741983004
  eval_wall_s: 5.7
  load_avg_1min: 2.02
  validation:
    success_rate: 0.0
    median_error_m: 0.027415703687072857
- steps: 6250
  wall_s: 39.5
  success_rate: 0.1
  median_error_m: 0.01663090811397881
  eval_wall_s: 5.2
  load_avg_1min: 2.09
  validation:
    success_rate: 0.05
    median_error_m: 0.016172469051721938
- steps: 7500
  wall_s: 48.7
  success_rate: 0.15
  median_error_m: 0.008059186463103302
  eval_wall_s: 5.0
  load_avg_1min: 2.06
  validation:
    success_rate: 0.2
    median_error_m: 0.009124612655724952
- steps: 8750
  wall_s: 58.1
  success_rate: 0.5
  median_error_m: 0.00502544616043483
  eval_wall_s: 3.1
  load_avg_1min: 2.05
  validation:
    success_rate: 0.4
    median_error_m: 0.00577621743853254
- steps: 10000
  wall_s: 68.0
  success_rate: 0.7
  median_error_m: 0.0029572962697278636
  eval_wall_s: 2.0
  load_avg_1min: 2.04
  validation:
    success_rate: 0.6
    median_error_m: 0.003502569930330765
- steps: 11250
  wall_s: 84.0
  success_rate: 1.0
  median_error_m: 0.00248227126212457
  eval_wall_s: 0.5
  load_avg_1min: 2.25
  validation:
    success_rate: 0.95
    median_error_m: 0.002141487246046146
- steps: 12500
  wall_s: 99.0
  success_rate: 0.95
  median_error_m: 0.0023098583369279774
  eval_wall_s: 1.0
  load_avg_1min: 2.46
  validation:
    success_rate: 0.95
    median_error_m: 0.0026648439175986013
- steps: 13750
  wall_s: 114.0
  success_rate: 1.0
  median_error_m: 0.001765550222785336
  eval_wall_s: 0.5
  load_avg_1min: 2.66
  validation:
    success_rate: 1.0
    median_error_m: 0.0017389298451215333
- steps: 15000
  wall_s: 125.9
  success_rate: 1.0
  median_error_m: 0.0011069881395126065
  eval_wall_s: 0.3
  load_avg_1min: 2.66
  validation:
    success_rate: 1.0
    median_error_m: 0.0012732047904506234
- steps: 16250
  wall_s: 135.7
  success_rate: 1.0
  median_error_m: 0.001409581480056041
  eval_wall_s: 0.3
  load_avg_1min: 2.56
  validation:
    success_rate: 1.0
    median_error_m: 0.0012752050921991127
- steps: 17500
  wall_s: 145.7
  success_rate: 1.0
  median_error_m: 0.00109590222041305
  eval_wall_s: 0.3
  load_avg_1min: 2.47
  validation:
    success_rate: 1.0
    median_error_m: 0.0012951720080878158
- steps: 18750
  wall_s: 158.8
  success_rate: 1.0
  median_error_m: 0.001624180995549763
  eval_wall_s: 0.7
  load_avg_1min: 2.44
  validation:
    success_rate: 1.0
    median_error_m: 0.0013784088250766782
- steps: 20000
  wall_s: 182.0
  success_rate: 1.0
  median_error_m: 0.0014257112092829404
  eval_wall_s: 0.7
  load_avg_1min: 2.97
  validation:
    success_rate: 1.0
    median_error_m: 0.001436489439541078
- steps: 21250
  wall_s: 200.1
  success_rate: 1.0
  median_error_m: 0.001516304119383284
  eval_wall_s: 0.6
  load_avg_1min: 3.11
  validation:
    success_rate: 1.0
    median_error_m: 0.0008901558482870841
- steps: 22500
  wall_s: 216.7
  success_rate: 1.0
  median_error_m: 0.0008087374580210804
  eval_wall_s: 0.6
  load_avg_1min: 3.08
  validation:
    success_rate: 1.0
    median_error_m: 0.001151444171323254
- steps: 23750
  wall_s: 232.7
  success_rate: 1.0
  median_error_m: 0.0006458295049614358
  eval_wall_s: 0.5
  load_avg_1min: 3.06
  validation:
    success_rate: 1.0
    median_error_m: 0.0007755180527377186
- steps: 25000
  wall_s: 252.0
  success_rate: 1.0
  median_error_m: 0.0006642635321340875
  eval_wall_s: 0.6
  load_avg_1min: 3.26
  validation:
    success_rate: 1.0
    median_error_m: 0.0006218384651108853
steps_per_s: 99.2
held_out:
  success_rate: 1.0
  median_error_m: 0.002147660081776645
