task: mixing-hier
algo: ddpg
seed: 2
recipe: residual
steps: 30000
wall_s: 615.6
episodes: 20 (seeds 1000-1019)
score: 0.8766
teacher: arrangement-planner
teacher_score: 0.8769
classical: planner
classical_score: 0.702
episode_scores:
- 0.8698
- 0.8854
- 0.8911
- 0.8935
- 0.8651
- 0.8667
- 0.8927
- 0.8921
- 0.8644
- 0.8429
- 0.8745
- 0.8526
- 0.8772
- 0.8944
- 0.8803
- 0.8877
- 0.902
- 0.857
- 0.8611
- 0.8807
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
  - -9601.82
  - -9304.23
  - -9268.35
  - -10029.04
  mean_score:
  - 0.8703
  - 0.8703
  - 0.8703
  - 0.8703
  - 0.8703
  - 0.8703
  score_seeds: 40002-40006
  teacher_score: 0.8703
