task: shaping-20-hier
algo: ddpg
seed: 2
recipe: residual
steps: 20000
wall_s: 526.2
episodes: 20 (seeds 1000-1019)
score: 0.9937
teacher: arrangement-planner
teacher_score: 0.9937
classical: planner
classical_score: 0.9232
episode_scores:
- 0.9934
- 0.9945
- 0.9938
- 0.994
- 0.9929
- 0.9937
- 0.9938
- 0.9936
- 0.9929
- 0.9931
- 0.9935
- 0.9936
- 0.994
- 0.9938
- 0.9936
- 0.9938
- 0.9941
- 0.9939
- 0.9935
- 0.9936
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  mean_return:
  - -12730.11
  - -12677.85
  - -12753.31
  - -12654.71
  mean_score:
  - 0.9934
  - 0.9934
  - 0.9934
  - 0.9934
  score_seeds: 40002-40021
  teacher_score: 0.9934
callback_episodes: 20
coils_substeps: 16
