task: mixing-nodyn
algo: sac
seed: 1
recipe: residual
steps: 30000
wall_s: 642.1
episodes: 20 (seeds 1000-1019)
score: 0.88
teacher: arrangement
teacher_score: 0.88
classical: gradient
classical_score: 0.8184
episode_scores:
- 0.8693
- 0.8851
- 0.8907
- 0.893
- 0.865
- 0.8662
- 0.8924
- 0.8915
- 0.8646
- 0.8771
- 0.875
- 0.8527
- 0.8778
- 0.8944
- 0.8796
- 0.887
- 0.9015
- 0.8565
- 0.8996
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
  - -1677.34
  - -1677.74
  - -1685.91
  - -1676.17
  - -1676.4
  - -1675.06
  mean_score:
  - 0.8723
  - 0.8723
  - 0.8723
  - 0.8723
  - 0.8722
  - 0.8722
  score_seeds: 40001-40020
  teacher_score: 0.8723
callback_episodes: 20
coils_substeps: 16
