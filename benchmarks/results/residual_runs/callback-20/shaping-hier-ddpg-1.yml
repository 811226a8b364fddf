task: shaping-hier
algo: ddpg
seed: 1
recipe: residual
steps: 20000
wall_s: 768.5
episodes: 20 (seeds 1000-1019)
score: 0.9985
teacher: arrangement-planner
teacher_score: 0.9985
classical: planner
classical_score: 0.9228
episode_scores:
- 0.9986
- 0.999
- 0.9985
- 0.9987
- 0.9987
- 0.9976
- 0.9987
- 0.9982
- 0.9985
- 0.9984
- 0.9986
- 0.9987
- 0.9986
- 0.9987
- 0.9988
- 0.9984
- 0.9979
- 0.9988
- 0.9988
- 0.9987
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  mean_return:
  - -13112.96
  - -13396.28
  - -13194.99
  - -13202.14
  mean_score:
  - 0.9986
  - 0.9986
  - 0.9986
  - 0.9986
  score_seeds: 40001-40020
  teacher_score: 0.9986
callback_episodes: 20
coils_substeps: 16
