task: mixing-hier
algo: sac
seed: 0
recipe: residual
steps: 30000
wall_s: 1787.0
episodes: 20 (seeds 1000-1019)
score: 0.8782
teacher: arrangement-planner
teacher_score: 0.8769
classical: planner
classical_score: 0.7017
episode_scores:
- 0.87
- 0.8852
- 0.891
- 0.8934
- 0.8653
- 0.8664
- 0.8927
- 0.8922
- 0.8645
- 0.8773
- 0.8743
- 0.8527
- 0.8773
- 0.8942
- 0.8802
- 0.8875
- 0.9019
- 0.8571
- 0.8604
- 0.881
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  - 25000
  - 30000
  mean_return:
  - -10366.48
  - -9333.76
  - -9592.84
  - -9462.48
  - -9382.76
  - -9617.18
