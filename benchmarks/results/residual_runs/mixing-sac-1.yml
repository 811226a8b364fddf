task: mixing
algo: sac
seed: 1
recipe: residual
steps: 30000
wall_s: 504.4
episodes: 20 (seeds 1000-1019)
score: 0.8752
teacher: arrangement
teacher_score: 0.8798
classical: gradient
classical_score: 0.7724
episode_scores:
- 0.8688
- 0.8791
- 0.8886
- 0.8883
- 0.8613
- 0.852
- 0.8854
- 0.8903
- 0.8587
- 0.8681
- 0.8663
- 0.8462
- 0.8802
- 0.894
- 0.8736
- 0.8885
- 0.9018
- 0.8396
- 0.8998
- 0.8727
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  - 25000
  - 30000
  mean_return:
  - -1952.85
  - -1948.21
  - -1976.53
  - -1906.98
  - -1936.68
  - -1969.89
