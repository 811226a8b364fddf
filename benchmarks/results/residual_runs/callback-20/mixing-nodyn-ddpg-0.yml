task: mixing-nodyn
algo: ddpg
seed: 0
recipe: residual
steps: 30000
wall_s: 532.5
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
  - -1680.74
  - -1672.43
  - -1678.08
  - -1685.15
  - -1674.14
  - -1677.21
  mean_score:
  - 0.8731
  - 0.8731
  - 0.8731
  - 0.873
  - 0.873
  - 0.873
  score_seeds: 40000-40019
  teacher_score: 0.8731
callback_episodes: 20
coils_substeps: 16
