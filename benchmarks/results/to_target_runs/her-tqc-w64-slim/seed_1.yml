task: position
algo: tqc
arm: her-tqc-w64-slim
seed: 1
conf_file: zoo_configs/recipes/her/sac.yml
hyper_overrides:
  policy_kwargs: dict(net_arch=[64, 64])
  replay_buffer_class: tasks.policies.her_buffer.SlimHerReplayBuffer
env_overrides: {}
protocol: 2
eval_every: 2500
target: success >= 95% and median final distance <= 2 mm on check seeds 3000-3019,
  then scored on held-out seeds 1000-1019
steps: 27500
wall_s: 780.9
to_target:
  steps: 27500
  wall_s: 780.9
evaluations:
- steps: 2500
  wall_s: 36.4
  success_rate: 0.0
  median_error_m: 0.1211095372193142
  eval_wall_s: 6.3
  load_avg_1min: 1.64
- steps: 5000
  wall_s: 93.2
  success_rate: 0.1
  median_error_m: 0.010618303456024762
  eval_wall_s: 10.5
  load_avg_1min: 2.48
- steps: 7500
  wall_s: 167.1
  success_rate: 0.95
  median_error_m: 0.0031086117275014678
  eval_wall_s: 1.6
  load_avg_1min: 2.93
- steps: 10000
  wall_s: 252.7
  success_rate: 0.75
  median_error_m: 0.004294238995504528
  eval_wall_s: 2.9
  load_avg_1min: 3.15
- steps: 12500
  wall_s: 330.5
  success_rate: 0.7
  median_error_m: 0.003901943500757096
  eval_wall_s: 3.5
  load_avg_1min: 3.16
- steps: 15000
  wall_s: 420.1
  success_rate: 0.6
  median_error_m: 0.0033488215922726295
  eval_wall_s: 5.0
  load_avg_1min: 3.09
- steps: 17500
  wall_s: 508.6
  success_rate: 0.6
  median_error_m: 0.00419583808117084
  eval_wall_s: 4.9
  load_avg_1min: 3.07
- steps: 20000
  wall_s: 582.1
  success_rate: 0.8
  median_error_m: 0.003602383432094087
  eval_wall_s: 2.7
  load_avg_1min: 2.57
- steps: 22500
  wall_s: 647.6
  success_rate: 0.8
  median_error_m: 0.0020741929427040605
  eval_wall_s: 3.6
  load_avg_1min: 2.51
- steps: 25000
  wall_s: 723.6
  success_rate: 0.9
  median_error_m: 0.0024630124644957163
  eval_wall_s: 2.3
  load_avg_1min: 2.75
- steps: 27500
  wall_s: 780.9
  success_rate: 1.0
  median_error_m: 0.0015912407113734452
  eval_wall_s: 0.5
  load_avg_1min: 2.3
steps_per_s: 35.2
held_out:
  success_rate: 1.0
  median_error_m: 0.0015689979104379459
