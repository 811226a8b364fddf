task: shaping-hier
algo: ddpg
seed: 0
recipe: residual
steps: 20000
wall_s: 2375.2
episodes: 20 (seeds 1000-1019)
score: 0.9985
teacher: arrangement-planner
teacher_score: 0.9985
classical: planner
classical_score: 0.9228
episode_scores:
- 0.9987
- 0.9989
- 0.9985
- 0.9987
- 0.9987
- 0.9973
- 0.9986
- 0.9982
- 0.9985
- 0.9987
- 0.9982
- 0.9987
- 0.9985
- 0.9989
- 0.9988
- 0.9987
- 0.9979
- 0.9988
- 0.9988
- 0.9986
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  mean_return:
  - -14087.4
  - -13669.31
  - -13450.56
  - -13330.44
  mean_score:
  - 0.9984
  - 0.9984
  - 0.9984
  - 0.9984
  score_seeds: 40000-40004
  teacher_score: 0.9984
