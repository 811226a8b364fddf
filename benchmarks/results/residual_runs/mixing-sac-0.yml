task: mixing
algo: sac
seed: 0
recipe: residual
steps: 30000
wall_s: 1105.7
episodes: 20 (seeds 1000-1019)
score: 0.8781
teacher: arrangement
teacher_score: 0.8798
classical: gradient
classical_score: 0.7724
episode_scores:
- 0.8733
- 0.8887
- 0.8826
- 0.8969
- 0.8607
- 0.8625
- 0.8918
- 0.885
- 0.8672
- 0.8815
- 0.8668
- 0.8471
- 0.8803
- 0.8913
- 0.8746
- 0.8768
- 0.9045
- 0.8561
- 0.9006
- 0.8746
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
  - -1996.01
  - -1973.9
  - -1954.57
  - -1967.95
