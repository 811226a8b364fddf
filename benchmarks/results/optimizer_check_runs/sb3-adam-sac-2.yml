arm: sb3-adam
task: shaping
recipe: residual-arrangement
algo: sac
seed: 2
steps: 30000
wall_s: 370.5
sessions: 1
policy_kwargs: '{''net_arch'': [64, 64], ''optimizer_kwargs'': {''fused'': False},
  ''teacher_pull'': 1.0}'
episodes: 20 (seeds 1000-1019)
score: 0.9966
teacher: arrangement
teacher_score: 0.9988
load_1min_at_end: 1.85
run: logs/optimizer_check/sb3-adam/sac/seed_2/sac/MagManTask-shaping-v0_1
