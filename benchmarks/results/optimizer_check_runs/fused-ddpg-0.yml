arm: fused
task: shaping
recipe: residual-arrangement
algo: ddpg
seed: 0
steps: 30000
wall_s: 239.2
sessions: 1
policy_kwargs: '{''net_arch'': [64, 64], ''teacher_pull'': 10.0}'
episodes: 20 (seeds 1000-1019)
score: 0.9985
teacher: arrangement
teacher_score: 0.9988
load_1min_at_end: 2.0
run: logs/optimizer_check/fused/ddpg/seed_0/ddpg/MagManTask-shaping-v0_1
