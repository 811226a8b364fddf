task: shaping-nodyn
algo: ddpg
seed: 2
recipe: residual
steps: 30000
wall_s: 241.2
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
  - -1991.86
  - -2015.25
  - -1979.03
  - -2006.23
  - -1981.53
  - -1986.3
  mean_score:
  - 0.9988
  - 0.9988
  - 0.9988
  - 0.9988
  - 0.9988
  - 0.9988
  score_seeds: 40002-40021
  teacher_score: 0.9988
callback_episodes: 20
coils_substeps: 16
