task: shaping
algo: ddpg
seed: 2
recipe: residual
steps: 30000
wall_s: 360.1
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
  - -3628.02
  - -3554.45
  - -3485.45
  - -3515.46
  - -3598.64
  - -3589.27
