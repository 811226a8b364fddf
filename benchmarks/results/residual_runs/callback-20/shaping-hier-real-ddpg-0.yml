task: shaping-hier-real
algo: ddpg
seed: 0
recipe: residual
steps: 20000
wall_s: 561.8
episodes: 20 (seeds 1000-1019)
score: 0.9939
teacher: arrangement-planner
teacher_score: 0.9873
classical: planner
classical_score: 0.893
episode_scores:
- 0.9976
- 0.9982
- 0.9982
- 0.9192
- 0.9979
- 0.997
- 0.9982
- 0.9976
- 0.9976
- 0.9974
- 0.9976
- 0.9982
- 0.9986
- 0.9984
- 0.9978
- 0.9975
- 0.9973
- 0.998
- 0.9979
- 0.9982
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  mean_return:
  - -16964.11
  - -18523.49
  - -17307.24
  - -16941.59
  mean_score:
  - 0.9947
  - 0.9947
  - 0.981
  - 0.9925
  score_seeds: 40000-40019
  teacher_score: 0.9947
callback_episodes: 20
coils_substeps: 16
