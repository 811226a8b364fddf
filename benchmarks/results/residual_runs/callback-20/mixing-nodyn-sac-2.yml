task: mixing-nodyn
algo: sac
seed: 2
recipe: residual
steps: 30000
wall_s: 511.4
episodes: 20 (seeds 1000-1019)
score: 0.88
teacher: arrangement
teacher_score: 0.88
classical: gradient
classical_score: 0.8184
episode_scores:
- 0.8694
- 0.8852
- 0.8906
- 0.893
- 0.8651
- 0.8665
- 0.8925
- 0.8917
- 0.8645
- 0.8772
- 0.8748
- 0.8531
- 0.8774
- 0.8944
- 0.8796
- 0.8871
- 0.9015
- 0.8566
- 0.8996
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
  - -1684.75
  - -1675.0
  - -1678.37
  - -1694.39
  - -1679.26
  - -1685.72
  mean_score:
  - 0.8743
  - 0.8743
  - 0.8743
  - 0.8742
  - 0.8743
  - 0.8742
  score_seeds: 40002-40021
  teacher_score: 0.8743
callback_episodes: 20
coils_substeps: 16
