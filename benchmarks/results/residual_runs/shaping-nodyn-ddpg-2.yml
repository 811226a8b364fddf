task: shaping-nodyn
algo: ddpg
seed: 2
recipe: residual
steps: 30000
wall_s: 246.2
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
  - -2013.97
  - -1996.27
  - -1985.37
  - -1991.76
  - -2007.3
  - -2011.11
  mean_score:
  - 0.9986
  - 0.9986
  - 0.9986
  - 0.9986
  - 0.9986
  - 0.9986
  score_seeds: 40002-40006
  teacher_score: 0.9986
callback_episodes: 5
coils_substeps: 16
