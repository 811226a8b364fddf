task: shaping-nodyn
algo: ddpg
seed: 1
recipe: residual
steps: 30000
wall_s: 208.4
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
  - -1948.87
  - -1981.41
  - -1943.25
  - -1981.78
  - -1999.5
  - -1952.27
  mean_score:
  - 0.9985
  - 0.9985
  - 0.9985
  - 0.9985
  - 0.9985
  - 0.9985
  score_seeds: 40001-40005
  teacher_score: 0.9985
callback_episodes: 5
coils_substeps: 16
