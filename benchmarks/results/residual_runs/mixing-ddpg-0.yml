task: mixing
algo: ddpg
seed: 0
recipe: residual
steps: 30000
wall_s: 863.8
episodes: 20 (seeds 1000-1019)
score: 0.8799
teacher: arrangement
teacher_score: 0.8798
classical: gradient
classical_score: 0.7724
episode_scores:
- 0.873
- 0.8898
- 0.8945
- 0.8949
- 0.8649
- 0.8634
- 0.8898
- 0.8925
- 0.8617
- 0.8782
- 0.8689
- 0.8532
- 0.8761
- 0.895
- 0.8806
- 0.8869
- 0.9014
- 0.8523
- 0.9024
- 0.8791
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  - 25000
  - 30000
  mean_return:
  - -1984.24
  - -1926.11
  - -1985.82
  - -1963.1
  - -1940.63
  - -1956.61
