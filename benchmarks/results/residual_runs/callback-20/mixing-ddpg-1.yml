task: mixing
algo: ddpg
seed: 1
recipe: residual
steps: 30000
wall_s: 442.2
episodes: 20 (seeds 1000-1019)
score: 0.8795
teacher: arrangement
teacher_score: 0.8798
classical: gradient
classical_score: 0.7724
episode_scores:
- 0.8678
- 0.8868
- 0.89
- 0.8932
- 0.8601
- 0.8636
- 0.8912
- 0.8905
- 0.8637
- 0.8765
- 0.8738
- 0.853
- 0.8791
- 0.8938
- 0.8789
- 0.8859
- 0.9023
- 0.8586
- 0.9012
- 0.8792
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  - 25000
  - 30000
  mean_return:
  - -1947.33
  - -1938.73
  - -1972.87
  - -1940.87
  - -1957.53
  - -1944.43
  mean_score:
  - 0.8721
  - 0.8721
  - 0.8723
  - 0.8716
  - 0.8716
  - 0.8721
  score_seeds: 40001-40020
  teacher_score: 0.8721
callback_episodes: 20
coils_substeps: 16
