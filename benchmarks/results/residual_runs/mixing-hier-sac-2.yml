task: mixing-hier
algo: sac
seed: 2
recipe: residual
steps: 30000
wall_s: 1210.7
episodes: 20 (seeds 1000-1019)
score: 0.8767
teacher: arrangement-planner
teacher_score: 0.8769
classical: planner
classical_score: 0.702
episode_scores:
- 0.8697
- 0.8854
- 0.891
- 0.8935
- 0.8651
- 0.8666
- 0.8927
- 0.892
- 0.8644
- 0.8478
- 0.8743
- 0.8525
- 0.8773
- 0.8943
- 0.88
- 0.8877
- 0.902
- 0.8567
- 0.861
- 0.8806
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  - 25000
  - 30000
  mean_return:
  - -9494.68
  - -9655.53
  - -9601.73
  - -9308.23
  - -9268.66
  - -10048.43
  mean_score:
  - 0.8703
  - 0.8703
  - 0.8703
  - 0.8703
  - 0.8703
  - 0.8703
  score_seeds: 40002-40006
  teacher_score: 0.8703
