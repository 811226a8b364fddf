task: mixing-nodyn
algo: ddpg
seed: 2
recipe: residual
steps: 30000
wall_s: 395.8
episodes: 20 (seeds 1000-1019)
score: 0.88
teacher: arrangement
teacher_score: 0.88
classical: gradient
classical_score: 0.8184
episode_scores:
- 0.8691
- 0.8851
- 0.8906
- 0.893
- 0.8651
- 0.8662
- 0.8925
- 0.8915
- 0.8644
- 0.877
- 0.8749
- 0.8529
- 0.8774
- 0.8945
- 0.8797
- 0.8871
- 0.9015
- 0.8565
- 0.8997
- 0.8801
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  - 25000
  - 30000
  mean_return:
  - -1684.75
  - -1675.0
  - -1678.02
  - -1694.13
  - -1678.98
  - -1685.46
  mean_score:
  - 0.8743
  - 0.8743
  - 0.8743
  - 0.8743
  - 0.8743
  - 0.8743
  score_seeds: 40002-40021
  teacher_score: 0.8743
callback_episodes: 20
coils_substeps: 16
