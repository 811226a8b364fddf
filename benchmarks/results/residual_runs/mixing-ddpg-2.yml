task: mixing
algo: ddpg
seed: 2
recipe: residual
steps: 30000
wall_s: 333.3
episodes: 20 (seeds 1000-1019)
score: 0.88
teacher: arrangement
teacher_score: 0.8798
classical: gradient
classical_score: 0.7724
episode_scores:
- 0.8696
- 0.8821
- 0.8916
- 0.8932
- 0.8631
- 0.8697
- 0.8914
- 0.8897
- 0.8647
- 0.8758
- 0.8777
- 0.8544
- 0.8724
- 0.8938
- 0.878
- 0.8881
- 0.903
- 0.8618
- 0.8973
- 0.8836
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
  - -1992.94
  - -1923.02
  - -1938.08
  - -1952.4
