task: shaping-hier-real
algo: sac
seed: 1
recipe: residual
steps: 20000
wall_s: 968.4
episodes: 20 (seeds 1000-1019)
score: 0.9978
teacher: arrangement-planner
teacher_score: 0.9915
classical: planner
classical_score: 0.897
episode_scores:
- 0.9976
- 0.9982
- 0.9976
- 0.9977
- 0.9979
- 0.997
- 0.9983
- 0.9976
- 0.9975
- 0.9978
- 0.9976
- 0.9982
- 0.9986
- 0.9984
- 0.9977
- 0.9977
- 0.9975
- 0.9979
- 0.9978
- 0.9981
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  mean_return:
  - -16027.95
  - -15468.54
  - -15767.59
  - -17247.62
  mean_score:
  - 0.979
  - 0.979
  - 0.9785
  - 0.981
  score_seeds: 40001-40005
  teacher_score: 0.979
