task: shaping
algo: tqc
seed: 0
recipe: residual-arrangement
steps: 30000
wall_s: 724.8
episodes: 20 (seeds 1000-1019)
score: 0.9978
teacher: arrangement
teacher_score: 0.9988
classical: gradient
classical_score: 0.9778
episode_scores:
- 0.9975
- 0.9977
- 0.9984
- 0.9974
- 0.9968
- 0.9973
- 0.9981
- 0.9979
- 0.9977
- 0.9978
- 0.9973
- 0.997
- 0.9987
- 0.9983
- 0.9979
- 0.9984
- 0.9978
- 0.9978
- 0.9983
- 0.9982
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  - 25000
  - 30000
  mean_return:
  - -2878.99
  - -2797.32
  - -2768.11
  - -2724.8
  - -2750.24
  - -2731.94
  mean_score:
  - 0.9985
  - 0.9985
  - 0.9976
  - 0.9972
  - 0.9968
  - 0.9973
  score_seeds: 40000-40004
  teacher_score: 0.9985
callback_episodes: 5
coils_substeps: 16
