task: mixing
algo: ddpg
seed: 0
recipe: residual
steps: 30000
wall_s: 489.1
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
  - -1960.5
  - -1932.45
  - -1951.37
  - -1971.28
  - -1942.0
  - -1953.57
  mean_score:
  - 0.8729
  - 0.8729
  - 0.8718
  - 0.8722
  - 0.8719
  - 0.8717
  score_seeds: 40000-40019
  teacher_score: 0.8729
callback_episodes: 20
coils_substeps: 16
