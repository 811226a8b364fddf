task: position
algo: sac
arm: her-sac-w64-slim-fused-margin
seed: 2
conf_file: zoo_configs/recipes/her/sac.yml
hyper_overrides:
  replay_buffer_class: tasks.policies.her_buffer.SlimHerReplayBuffer
  policy_kwargs: dict(net_arch=[64, 64], optimizer_kwargs=dict(fused=True))
env_overrides: {}
protocol: 2
eval_every: 1250
target: success >= 95% and median final distance <= 2 mm on check seeds 3000-3019,
  then scored on held-out seeds 1000-1019
steps: 15000
wall_s: 111.8
to_target:
  steps: 15000
  wall_s: 111.8
evaluations:
- steps: 1250
  wall_s: 3.0
  success_rate: 0.0
  median_error_m: 0.10408447423682315
  eval_wall_s: 5.9
  load_avg_1min: 2.02
- steps: 2500
  wall_s: 12.7
  success_rate: 0.0
  median_error_m: 0.10501891849479761
  eval_wall_s: 5.9
  load_avg_1min: 2.01
- steps: 3750
  wall_s: 22.5
  success_rate: 0.0
  median_error_m: 0.05734557731042853
  eval_wall_s: 5.9
  load_avg_1min: 2.01
- steps: 5000
  wall_s: 32.4
  success_rate: 0.0
  median_error_m: 0.0259744731823184
  eval_wall_s: 5.8
  load_avg_1min: 2.01
- steps: 6250
  wall_s: 42.6
  success_rate: 0.15
  median_error_m: 0.009603181648928769
  eval_wall_s: 5.0
  load_avg_1min: 2.0
- steps: 7500
  wall_s: 53.5
  success_rate: 0.9
  median_error_m: 0.002543043459647627
  eval_wall_s: 0.9
  load_avg_1min: 2.0
- steps: 8750
  wall_s: 62.9
  success_rate: 0.55
  median_error_m: 0.003678342410694823
  eval_wall_s: 2.8
  load_avg_1min: 2.0
- steps: 10000
  wall_s: 72.5
  success_rate: 0.85
  median_error_m: 0.003116795978101815
  eval_wall_s: 1.1
  load_avg_1min: 2.0
- steps: 11250
  wall_s: 82.2
  success_rate: 1.0
  median_error_m: 0.002857537258468118
  eval_wall_s: 0.3
  load_avg_1min: 2.0
- steps: 12500
  wall_s: 92.0
  success_rate: 1.0
  median_error_m: 0.0023649070233511434
  eval_wall_s: 0.3
  load_avg_1min: 2.0
- steps: 13750
  wall_s: 102.2
  success_rate: 1.0
  median_error_m: 0.0016142388024611306
  eval_wall_s: 0.3
  load_avg_1min: 2.0
- steps: 15000
  wall_s: 111.8
  success_rate: 1.0
  median_error_m: 0.0014287283077658946
  eval_wall_s: 0.3
  load_avg_1min: 2.0
check_target:
- 1.0
- 0.0015
steps_per_s: 134.2
held_out:
  success_rate: 1.0
  median_error_m: 0.0010396142494365748
