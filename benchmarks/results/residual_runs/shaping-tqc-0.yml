task: shaping
algo: tqc
seed: 0
recipe: residual
steps: 30000
wall_s: 1112.8
episodes: 20 (seeds 1000-1019)
score: 0.977
teacher: gradient
teacher_score: 0.9778
classical: gradient
classical_score: 0.9778
episode_scores:
- 0.981
- 0.9791
- 0.9231
- 0.9803
- 0.9807
- 0.9931
- 0.9823
- 0.9795
- 0.9877
- 0.98
- 0.9902
- 0.9739
- 0.979
- 0.986
- 0.9889
- 0.9756
- 0.9845
- 0.9792
- 0.9324
- 0.9833
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  - 25000
  - 30000
  mean_return:
  - -3726.87
  - -3580.99
  - -3413.77
  - -3370.77
  - -3468.4
  - -3415.61
  mean_score:
  - 0.9871
  - 0.9871
  - 0.9858
  - 0.9862
  - 0.9865
  - 0.9866
  score_seeds: 40000-40004
  teacher_score: 0.9871
callback_episodes: 5
coils_substeps: 16
