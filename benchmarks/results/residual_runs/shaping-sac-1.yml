task: shaping
algo: sac
seed: 1
recipe: residual
steps: 30000
wall_s: 920.6
episodes: 20 (seeds 1000-1019)
score: 0.9761
teacher: gradient
teacher_score: 0.9778
classical: gradient
classical_score: 0.9778
episode_scores:
- 0.9801
- 0.9803
- 0.9235
- 0.9797
- 0.9797
- 0.9933
- 0.9806
- 0.9789
- 0.9894
- 0.9812
- 0.9901
- 0.9741
- 0.977
- 0.9822
- 0.9875
- 0.9747
- 0.9831
- 0.9776
- 0.9281
- 0.9814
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
  - -3368.72
  - -3378.82
  - -3492.53
  - -3304.94
