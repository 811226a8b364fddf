task: position
algo: sac
arm: her-sac-slim-fused-margin
seed: 2
conf_file: zoo_configs/recipes/her/sac.yml
hyper_overrides:
  replay_buffer_class: tasks.policies.her_buffer.SlimHerReplayBuffer
  policy_kwargs: dict(net_arch=[256, 256], optimizer_kwargs=dict(fused=True))
env_overrides: {}
protocol: 2
eval_every: 1250
target: success >= 95% and median final distance <= 2 mm on check seeds 3000-3019,
  then scored on held-out seeds 1000-1019
steps: 10000
wall_s: 176.1
to_target:
  steps: 10000
  wall_s: 176.1
evaluations:
- steps: 1250
  wall_s: 6.5
  success_rate: 0.0
  median_error_m: 0.10664477786001114
  eval_wall_s: 7.0
  load_avg_1min: 2.01
- steps: 2500
  wall_s: 30.3
  success_rate: 0.0
  median_error_m: 0.05039759621204522
  eval_wall_s: 5.8
  load_avg_1min: 2.0
- steps: 3750
  wall_s: 53.1
  success_rate: 0.0
  median_error_m: 0.027358136883672154
  eval_wall_s: 5.9
  load_avg_1min: 2.0
- steps: 5000
  wall_s: 77.6
  success_rate: 0.1
  median_error_m: 0.012524211910160857
  eval_wall_s: 5.7
  load_avg_1min: 2.08
- steps: 6250
  wall_s: 102.2
  success_rate: 0.65
  median_error_m: 0.0039651001775336285
  eval_wall_s: 2.4
  load_avg_1min: 2.05
- steps: 7500
  wall_s: 126.3
  success_rate: 0.85
  median_error_m: 0.0017960830870097928
  eval_wall_s: 1.2
  load_avg_1min: 2.11
- steps: 8750
  wall_s: 151.1
  success_rate: 1.0
  median_error_m: 0.0015880446735454135
  eval_wall_s: 0.4
  load_avg_1min: 1.79
- steps: 10000
  wall_s: 176.1
  success_rate: 1.0
  median_error_m: 0.0009954864411187017
  eval_wall_s: 0.4
  load_avg_1min: 1.52
check_target:
- 1.0
- 0.0015
steps_per_s: 56.8
held_out:
  success_rate: 1.0
  median_error_m: 0.0013345956502797199
