task: mixing-hier
algo: ddpg
seed: 1
recipe: residual
steps: 30000
wall_s: 1317.8
episodes: 20 (seeds 1000-1019)
score: 0.8765
teacher: arrangement-planner
teacher_score: 0.8769
classical: planner
classical_score: 0.702
episode_scores:
- 0.8698
- 0.8852
- 0.8911
- 0.8935
- 0.8651
- 0.8666
- 0.8926
- 0.8922
- 0.8645
- 0.8429
- 0.8745
- 0.8526
- 0.8772
- 0.8944
- 0.8802
- 0.8876
- 0.902
- 0.8569
- 0.8608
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
  - -9584.88
  - -9876.15
  - -9596.24
  - -9272.58
  - -9284.51
  - -10570.5
  mean_score:
  - 0.865
  - 0.865
  - 0.865
  - 0.8649
  - 0.8649
  - 0.865
  score_seeds: 40001-40005
  teacher_score: 0.865
