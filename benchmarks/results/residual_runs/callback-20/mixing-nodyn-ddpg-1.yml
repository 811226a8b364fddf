task: mixing-nodyn
algo: ddpg
seed: 1
recipe: residual
steps: 30000
wall_s: 454.1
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
- 0.8931
- 0.865
- 0.8663
- 0.8924
- 0.8915
- 0.8645
- 0.877
- 0.8749
- 0.8529
- 0.8775
- 0.8944
- 0.8797
- 0.8872
- 0.9015
- 0.8566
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
  - -1677.34
  - -1677.74
  - -1685.4
  - -1675.82
  - -1675.97
  - -1674.76
  mean_score:
  - 0.8723
  - 0.8723
  - 0.8723
  - 0.8723
  - 0.8723
  - 0.8723
  score_seeds: 40001-40020
  teacher_score: 0.8723
callback_episodes: 20
coils_substeps: 16
