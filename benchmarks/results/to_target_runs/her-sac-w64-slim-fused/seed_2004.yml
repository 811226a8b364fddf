task: position
algo: sac
arm: her-sac-w64-slim-fused
seed: 2004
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
wall_s: 175.1
to_target:
  steps: 13750
  wall_s: 93.0
evaluations:
- steps: 1250
  wall_s: 2.9
  success_rate: 0.0
  median_error_m: 0.11137581540903105
  eval_wall_s: 5.8
  load_avg_1min: 2.0
  validation:
    success_rate: 0.0
    median_error_m: 0.09897504327083922
- steps: 2500
  wall_s: 12.4
  success_rate: 0.0
  median_error_m: 0.12985895734684572
  eval_wall_s: 5.7
  load_avg_1min: 2.0
  validation:
    success_rate: 0.0
    median_error_m: 0.1459755600051983
- steps: 3750
  wall_s: 21.3
  success_rate: 0.0
  median_error_m: 0.10609098564470718
  eval_wall_s: 5.7
  load_avg_1min: 2.0
  validation:
    success_rate: 0.0
    median_error_m: 0.10405508111281656
- steps: 5000
  wall_s: 30.1
  success_rate: 0.0
  median_error_m: 0.046563041246563436
  eval_wall_s: 5.7
  load_avg_1min: 2.0
  validation:
    success_rate: 0.0
    median_error_m: 0.04715032721552291
- steps: 6250
  wall_s: 39.3
  success_rate: 0.05
  median_error_m: 0.027413104591809165
  eval_wall_s: 5.4
  load_avg_1min: 2.0
  validation:
    success_rate: 0.1
    median_error_m: 0.021473746406433687
- steps: 7500
  wall_s: 48.3
  success_rate: 0.4
  median_error_m: 0.00578761738394383
  eval_wall_s: 3.7
  load_avg_1min: 2.07
  validation:
    success_rate: 0.4
    median_error_m: 0.006583615013783649
- steps: 8750
  wall_s: 57.3
  success_rate: 0.55
  median_error_m: 0.004832928066714628
  eval_wall_s: 2.7
  load_avg_1min: 2.05
  validation:
    success_rate: 0.5
    median_error_m: 0.00516125404712962
- steps: 10000
  wall_s: 66.1
  success_rate: 1.0
  median_error_m: 0.00259085368730336
  eval_wall_s: 0.3
  load_avg_1min: 2.04
  validation:
    success_rate: 0.95
    median_error_m: 0.002841828608352753
- steps: 11250
  wall_s: 75.0
  success_rate: 1.0
  median_error_m: 0.0021669364185953645
  eval_wall_s: 0.3
  load_avg_1min: 2.03
  validation:
    success_rate: 1.0
    median_error_m: 0.0023495538205668535
- steps: 12500
  wall_s: 84.0
  success_rate: 0.95
  median_error_m: 0.0024655788297904407
  eval_wall_s: 0.6
  load_avg_1min: 2.03
  validation:
    success_rate: 0.95
    median_error_m: 0.002263980173915784
- steps: 13750
  wall_s: 93.0
  success_rate: 1.0
  median_error_m: 0.0017423281975184083
  eval_wall_s: 0.3
  load_avg_1min: 2.02
  validation:
    success_rate: 1.0
    median_error_m: 0.0019757174395026622
- steps: 15000
  wall_s: 101.9
  success_rate: 1.0
  median_error_m: 0.0016480830058080657
  eval_wall_s: 0.3
  load_avg_1min: 2.02
  validation:
    success_rate: 1.0
    median_error_m: 0.0018641166347538767
- steps: 16250
  wall_s: 110.9
  success_rate: 1.0
  median_error_m: 0.0012085516974731669
  eval_wall_s: 0.3
  load_avg_1min: 2.02
  validation:
    success_rate: 1.0
    median_error_m: 0.0012597940208120945
- steps: 17500
  wall_s: 119.9
  success_rate: 1.0
  median_error_m: 0.0009175471469632712
  eval_wall_s: 0.3
  load_avg_1min: 2.01
  validation:
    success_rate: 1.0
    median_error_m: 0.000944407158402777
- steps: 18750
  wall_s: 129.0
  success_rate: 1.0
  median_error_m: 0.0006176464990168709
  eval_wall_s: 0.3
  load_avg_1min: 2.01
  validation:
    success_rate: 1.0
    median_error_m: 0.0005996457325649564
- steps: 20000
  wall_s: 138.1
  success_rate: 1.0
  median_error_m: 0.000681518059479031
  eval_wall_s: 0.3
  load_avg_1min: 2.01
  validation:
    success_rate: 1.0
    median_error_m: 0.0005567221367762569
- steps: 21250
  wall_s: 147.2
  success_rate: 1.0
  median_error_m: 0.0007933650180121267
  eval_wall_s: 0.3
  load_avg_1min: 2.01
  validation:
    success_rate: 1.0
    median_error_m: 0.0005937004476280902
- steps: 22500
  wall_s: 156.5
  success_rate: 1.0
  median_error_m: 0.0007186351681202709
  eval_wall_s: 0.3
  load_avg_1min: 2.0
  validation:
    success_rate: 1.0
    median_error_m: 0.0007185376543875862
- steps: 23750
  wall_s: 165.8
  success_rate: 1.0
  median_error_m: 0.0005677697967451093
  eval_wall_s: 0.3
  load_avg_1min: 2.0
  validation:
    success_rate: 1.0
    median_error_m: 0.0006426112617501272
- steps: 25000
  wall_s: 175.1
  success_rate: 1.0
  median_error_m: 0.0005385415427090077
  eval_wall_s: 0.3
  load_avg_1min: 2.08
  validation:
    success_rate: 1.0
    median_error_m: 0.0005847116293936657
steps_per_s: 142.7
held_out:
  success_rate: 1.0
  median_error_m: 0.0018617103673083998
