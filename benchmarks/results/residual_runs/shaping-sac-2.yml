task: shaping
algo: sac
seed: 2
recipe: residual
steps: 30000
wall_s: 986.1
episodes: 20 (seeds 1000-1019)
score: 0.9764
teacher: gradient
teacher_score: 0.9778
classical: gradient
classical_score: 0.9778
episode_scores:
- 0.9805
- 0.9794
- 0.9257
- 0.9795
- 0.9783
- 0.992
- 0.982
- 0.9789
- 0.9875
- 0.9806
- 0.9896
- 0.9738
- 0.9775
- 0.9868
- 0.9892
- 0.9747
- 0.9835
- 0.9784
- 0.9281
- 0.9819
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
  - -3538.46
  - -3542.0
  - -3638.04
  - -3609.3
