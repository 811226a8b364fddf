task: shaping-hier-real
algo: sac
seed: 1
recipe: residual
steps: 20000
wall_s: 649.3
episodes: 20 (seeds 1000-1019)
score: 0.9978
teacher: arrangement-planner
teacher_score: 0.9873
classical: planner
classical_score: 0.893
episode_scores:
- 0.9979
- 0.998
- 0.9976
- 0.9978
- 0.9977
- 0.997
- 0.9981
- 0.9976
- 0.9975
- 0.9975
- 0.9976
- 0.9982
- 0.9986
- 0.998
- 0.9975
- 0.9973
- 0.998
- 0.9979
- 0.9975
- 0.9982
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  mean_return:
  - -15577.11
  - -16786.69
  - -18278.48
  - -16968.2
  mean_score:
  - 0.9947
  - 0.9947
  - 0.9862
  - 0.9939
  score_seeds: 40001-40020
  teacher_score: 0.9947
callback_episodes: 20
coils_substeps: 16
