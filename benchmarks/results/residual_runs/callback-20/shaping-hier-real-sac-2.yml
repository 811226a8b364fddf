task: shaping-hier-real
algo: sac
seed: 2
recipe: residual
steps: 20000
wall_s: 636.3
episodes: 20 (seeds 1000-1019)
score: 0.9936
teacher: arrangement-planner
teacher_score: 0.9873
classical: planner
classical_score: 0.893
episode_scores:
- 0.9976
- 0.998
- 0.9976
- 0.9977
- 0.998
- 0.997
- 0.9232
- 0.9976
- 0.9972
- 0.9974
- 0.9978
- 0.9982
- 0.9986
- 0.9984
- 0.9894
- 0.9975
- 0.9975
- 0.9981
- 0.9978
- 0.9981
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  mean_return:
  - -18010.52
  - -18407.88
  - -17559.04
  - -17250.79
  mean_score:
  - 0.9947
  - 0.9947
  - 0.9929
  - 0.987
  score_seeds: 40002-40021
  teacher_score: 0.9947
callback_episodes: 20
coils_substeps: 16
