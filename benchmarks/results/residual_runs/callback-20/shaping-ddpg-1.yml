task: shaping
algo: ddpg
seed: 1
recipe: residual
steps: 30000
wall_s: 254.3
episodes: 20 (seeds 1000-1019)
score: 0.9771
teacher: gradient
teacher_score: 0.9778
classical: gradient
classical_score: 0.9778
episode_scores:
- 0.9819
- 0.9802
- 0.9237
- 0.9809
- 0.98
- 0.993
- 0.9829
- 0.9798
- 0.9896
- 0.9815
- 0.9908
- 0.9728
- 0.9781
- 0.9855
- 0.9895
- 0.9747
- 0.9846
- 0.9807
- 0.9293
- 0.9824
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  - 25000
  - 30000
  mean_return:
  - -3327.27
  - -3504.63
  - -3426.31
  - -3398.27
  - -3403.39
  - -3362.55
  mean_score:
  - 0.9833
  - 0.9833
  - 0.9831
  - 0.983
  - 0.9829
  - 0.9825
  score_seeds: 40001-40020
  teacher_score: 0.9833
callback_episodes: 20
coils_substeps: 16
