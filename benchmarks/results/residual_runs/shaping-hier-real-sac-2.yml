task: shaping-hier-real
algo: sac
seed: 2
recipe: residual
steps: 20000
wall_s: 1967.5
episodes: 20 (seeds 1000-1019)
score: 0.9977
teacher: arrangement-planner
teacher_score: 0.9915
classical: planner
classical_score: 0.897
episode_scores:
- 0.9979
- 0.9982
- 0.9981
- 0.9978
- 0.9979
- 0.997
- 0.9982
- 0.9976
- 0.9974
- 0.9977
- 0.9977
- 0.9983
- 0.9986
- 0.9984
- 0.9948
- 0.9977
- 0.9977
- 0.9979
- 0.9973
- 0.9981
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  mean_return:
  - -15697.37
  - -15830.98
  - -18415.23
  - -16648.61
  mean_score:
  - 0.9791
  - 0.9791
  - 0.9735
  - 0.979
  score_seeds: 40002-40006
  teacher_score: 0.9791
