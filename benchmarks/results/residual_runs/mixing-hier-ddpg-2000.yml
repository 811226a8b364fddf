task: mixing-hier
algo: ddpg
seed: 2000
recipe: residual
steps: 30000
wall_s: 1430.1
episodes: 20 (seeds 1000-1019)
score: 0.8399
teacher: arrangement-planner
teacher_score: 0.8399
classical: planner
classical_score: 0.7009
episode_scores:
- 0.8698
- 0.8855
- 0.8911
- 0.8935
- 0.865
- 0.8666
- 0.8927
- 0.8922
- 0.8271
- 0.5902
- 0.8745
- 0.8526
- 0.8773
- 0.8943
- 0.6369
- 0.8876
- 0.7039
- 0.857
- 0.86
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
  - -9387.14
  - -9882.56
  - -9728.61
  - -9524.29
  - -10117.13
  - -9842.37
  mean_score:
  - 0.8696
  - 0.8696
  - 0.8696
  - 0.8696
  - 0.8696
  - 0.8696
  score_seeds: 42000-42004
  teacher_score: 0.8696
coils_substeps: 16
