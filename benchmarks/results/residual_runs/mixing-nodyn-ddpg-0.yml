task: mixing-nodyn
algo: ddpg
seed: 0
recipe: residual
steps: 30000
wall_s: 875.1
episodes: 20 (seeds 1000-1019)
score: 0.88
teacher: arrangement
teacher_score: 0.88
classical: gradient
classical_score: 0.8184
episode_scores:
- 0.8692
- 0.8852
- 0.8906
- 0.893
- 0.8649
- 0.8662
- 0.8924
- 0.8915
- 0.8645
- 0.8771
- 0.875
- 0.8529
- 0.8774
- 0.8944
- 0.8796
- 0.8871
- 0.9016
- 0.8565
- 0.8997
- 0.8802
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  - 25000
  - 30000
  mean_return:
  - -1689.75
  - -1669.99
  - -1687.81
  - -1679.15
  - -1677.35
  - -1679.04
