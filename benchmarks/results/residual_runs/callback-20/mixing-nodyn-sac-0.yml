task: mixing-nodyn
algo: sac
seed: 0
recipe: residual
steps: 30000
wall_s: 711.1
episodes: 20 (seeds 1000-1019)
score: 0.88
teacher: arrangement
teacher_score: 0.88
classical: gradient
classical_score: 0.8184
episode_scores:
- 0.8691
- 0.8853
- 0.8906
- 0.8929
- 0.8649
- 0.8663
- 0.8925
- 0.8915
- 0.8645
- 0.8772
- 0.8753
- 0.8527
- 0.8775
- 0.8946
- 0.8796
- 0.8871
- 0.9016
- 0.8564
- 0.8998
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
  - -1678.43
  - -1685.57
  - -1674.59
  - -1677.59
  mean_score:
  - 0.8731
  - 0.8731
  - 0.873
  - 0.8731
  - 0.8731
  - 0.8731
  score_seeds: 40000-40019
  teacher_score: 0.8731
callback_episodes: 20
coils_substeps: 16
