task: shaping-hier-real
algo: ddpg
seed: 2
recipe: residual
steps: 20000
wall_s: 908.3
episodes: 20 (seeds 1000-1019)
score: 0.9978
teacher: arrangement-planner
teacher_score: 0.9873
classical: planner
classical_score: 0.893
episode_scores:
- 0.9979
- 0.9982
- 0.9976
- 0.9978
- 0.9977
- 0.9969
- 0.9981
- 0.9976
- 0.9972
- 0.9974
- 0.9976
- 0.9982
- 0.9986
- 0.9981
- 0.9977
- 0.9973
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
  - -18010.52
  - -18407.88
  - -16512.85
  - -18271.04
  mean_score:
  - 0.9947
  - 0.9947
  - 0.9729
  - 0.9826
  score_seeds: 40002-40021
  teacher_score: 0.9947
callback_episodes: 20
coils_substeps: 16
