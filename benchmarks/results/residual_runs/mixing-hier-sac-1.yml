task: mixing-hier
algo: sac
seed: 1
recipe: residual
steps: 30000
wall_s: 1119.9
episodes: 20 (seeds 1000-1019)
score: 0.8767
teacher: arrangement-planner
teacher_score: 0.8769
classical: planner
classical_score: 0.702
episode_scores:
- 0.8699
- 0.885
- 0.891
- 0.8936
- 0.8651
- 0.8666
- 0.8927
- 0.892
- 0.8645
- 0.8459
- 0.8746
- 0.8529
- 0.8772
- 0.8942
- 0.8801
- 0.8877
- 0.9021
- 0.8566
- 0.8605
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
  - -9584.88
  - -9876.15
  - -10131.1
  - -9845.87
  - -9481.95
  - -9512.15
  mean_score:
  - 0.865
  - 0.865
  - 0.865
  - 0.865
  - 0.865
  - 0.865
  score_seeds: 40001-40005
  teacher_score: 0.865
