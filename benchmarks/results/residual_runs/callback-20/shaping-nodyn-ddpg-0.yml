task: shaping-nodyn
algo: ddpg
seed: 0
recipe: residual
steps: 30000
wall_s: 357.4
episodes: 20 (seeds 1000-1019)
score: 0.9988
teacher: arrangement
teacher_score: 0.9988
classical: gradient
classical_score: 0.9795
episode_scores:
- 0.9987
- 0.999
- 0.9989
- 0.9987
- 0.9987
- 0.9984
- 0.9989
- 0.9987
- 0.9985
- 0.9987
- 0.9986
- 0.9988
- 0.9991
- 0.9989
- 0.9988
- 0.9988
- 0.9986
- 0.9988
- 0.9989
- 0.9988
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  - 25000
  - 30000
  mean_return:
  - -2001.71
  - -1992.79
  - -1980.92
  - -1986.13
  - -1988.36
  - -1986.16
  mean_score:
  - 0.9987
  - 0.9987
  - 0.9987
  - 0.9987
  - 0.9987
  - 0.9987
  score_seeds: 40000-40019
  teacher_score: 0.9987
callback_episodes: 20
coils_substeps: 16
