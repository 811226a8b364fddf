task: shaping-hier-real
algo: sac
seed: 0
recipe: residual
steps: 20000
wall_s: 1272.3
episodes: 20 (seeds 1000-1019)
score: 0.9972
teacher: arrangement-planner
teacher_score: 0.9915
classical: planner
classical_score: 0.897
episode_scores:
- 0.9979
- 0.9982
- 0.9982
- 0.9977
- 0.9978
- 0.997
- 0.9982
- 0.9976
- 0.9975
- 0.9967
- 0.9976
- 0.998
- 0.9986
- 0.9983
- 0.9852
- 0.9976
- 0.9973
- 0.9979
- 0.9979
- 0.9981
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  mean_return:
  - -17048.15
  - -15150.08
  - -18290.92
  - -17951.5
