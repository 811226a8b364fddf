task: mixing
algo: sac
seed: 2
recipe: residual
steps: 30000
wall_s: 1138.8
episodes: 20 (seeds 1000-1019)
score: 0.8758
teacher: arrangement
teacher_score: 0.8798
classical: gradient
classical_score: 0.7724
episode_scores:
- 0.8661
- 0.8764
- 0.8904
- 0.888
- 0.8499
- 0.8579
- 0.8861
- 0.887
- 0.8614
- 0.8737
- 0.874
- 0.843
- 0.8676
- 0.8983
- 0.8802
- 0.8836
- 0.9021
- 0.8574
- 0.8974
- 0.8764
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  - 25000
  - 30000
  mean_return:
  - -1972.35
  - -1973.9
  - -2002.43
  - -1949.15
  - -1945.5
  - -1966.82
