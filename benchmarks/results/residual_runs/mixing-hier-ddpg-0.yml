task: mixing-hier
algo: ddpg
seed: 0
recipe: residual
steps: 30000
wall_s: 792.1
episodes: 20 (seeds 1000-1019)
score: 0.8765
teacher: arrangement-planner
teacher_score: 0.8769
classical: planner
classical_score: 0.702
episode_scores:
- 0.8698
- 0.8853
- 0.8911
- 0.8936
- 0.865
- 0.8666
- 0.8927
- 0.8922
- 0.8644
- 0.843
- 0.8744
- 0.8526
- 0.8773
- 0.8944
- 0.8802
- 0.8877
- 0.9019
- 0.857
- 0.8611
- 0.8807
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  - 25000
  - 30000
  mean_return:
  - -9389.49
  - -9529.2
  - -9456.89
  - -9360.63
  - -9369.13
  - -9747.15
  mean_score:
  - 0.8676
  - 0.8676
  - 0.8676
  - 0.8675
  - 0.8675
  - 0.8675
  score_seeds: 40000-40004
  teacher_score: 0.8676
