task: shaping
algo: ddpg
seed: 1
recipe: residual
steps: 30000
wall_s: 419.8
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
  - -3259.05
  - -3394.14
  - -3345.23
  - -3361.29
  - -3510.41
  - -3324.43
