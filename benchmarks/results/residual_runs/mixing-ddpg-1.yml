task: mixing
algo: ddpg
seed: 1
recipe: residual
steps: 30000
wall_s: 359.5
episodes: 20 (seeds 1000-1019)
score: 0.8805
teacher: arrangement
teacher_score: 0.8798
classical: gradient
classical_score: 0.7724
episode_scores:
- 0.8731
- 0.8855
- 0.8916
- 0.8939
- 0.864
- 0.8682
- 0.8887
- 0.89
- 0.8642
- 0.8798
- 0.8708
- 0.8542
- 0.8792
- 0.8931
- 0.8809
- 0.8867
- 0.9036
- 0.8611
- 0.9006
- 0.8803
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
  - -1962.02
  - -1881.36
  - -1912.21
  - -1958.3
