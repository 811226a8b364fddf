task: shaping
algo: ddpg
seed: 2
recipe: residual
steps: 30000
wall_s: 238.6
episodes: 20 (seeds 1000-1019)
score: 0.9767
teacher: gradient
teacher_score: 0.9778
classical: gradient
classical_score: 0.9778
episode_scores:
- 0.9805
- 0.9794
- 0.9238
- 0.9795
- 0.9802
- 0.9931
- 0.983
- 0.9795
- 0.9897
- 0.9809
- 0.9903
- 0.9747
- 0.9777
- 0.985
- 0.989
- 0.9752
- 0.9842
- 0.9788
- 0.9287
- 0.9817
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  - 25000
  - 30000
  mean_return:
  - -3518.87
  - -3599.71
  - -3470.21
  - -3597.89
  - -3470.57
  - -3473.7
  mean_score:
  - 0.983
  - 0.983
  - 0.9825
  - 0.9825
  - 0.9824
  - 0.982
  score_seeds: 40002-40021
  teacher_score: 0.983
callback_episodes: 20
coils_substeps: 16
