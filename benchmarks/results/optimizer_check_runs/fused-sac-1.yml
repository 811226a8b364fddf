arm: fused
task: shaping
recipe: residual-arrangement
algo: sac
seed: 1
steps: 30000
wall_s: 386.1
sessions: 1
policy_kwargs: '{''net_arch'': [64, 64], ''teacher_pull'': 1.0}'
episodes: 20 (seeds 1000-1019)
score: 0.9972
teacher: arrangement
teacher_score: 0.9988
load_1min_at_end: 2.08
run: logs/optimizer_check/fused/sac/seed_1/sac/MagManTask-shaping-v0_1
