task: mixing
algo: sac
seed: 1
recipe: residual
steps: 30000
wall_s: 598.0
episodes: 20 (seeds 1000-1019)
score: 0.8768
teacher: arrangement
teacher_score: 0.8798
classical: gradient
classical_score: 0.7724
episode_scores:
- 0.8662
- 0.888
- 0.8897
- 0.891
- 0.8612
- 0.8611
- 0.8912
- 0.8824
- 0.8609
- 0.8714
- 0.8704
- 0.8403
- 0.8804
- 0.8909
- 0.8818
- 0.8862
- 0.8967
- 0.8495
- 0.9017
- 0.8756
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
  - -1990.49
  - -1951.77
  - -1971.64
  - -1954.3
  mean_score:
  - 0.8721
  - 0.8721
  - 0.8686
  - 0.865
  - 0.8663
  - 0.8671
  score_seeds: 40001-40020
  teacher_score: 0.8721
callback_episodes: 20
coils_substeps: 16
