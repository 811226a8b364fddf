task: shaping
algo: sac
seed: 2
recipe: residual
steps: 30000
wall_s: 352.0
episodes: 20 (seeds 1000-1019)
score: 0.9757
teacher: gradient
teacher_score: 0.9778
classical: gradient
classical_score: 0.9778
episode_scores:
- 0.9777
- 0.9778
- 0.9235
- 0.9806
- 0.9801
- 0.9911
- 0.9814
- 0.979
- 0.988
- 0.979
- 0.9874
- 0.9734
- 0.9773
- 0.9854
- 0.9887
- 0.9738
- 0.9845
- 0.9768
- 0.9277
- 0.981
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
  - -3484.15
  - -3634.3
  - -3477.21
  - -3489.73
  mean_score:
  - 0.983
  - 0.983
  - 0.9809
  - 0.981
  - 0.9812
  - 0.9811
  score_seeds: 40002-40021
  teacher_score: 0.983
callback_episodes: 20
coils_substeps: 16
