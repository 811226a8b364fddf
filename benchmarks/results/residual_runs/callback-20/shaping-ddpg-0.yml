task: shaping
algo: ddpg
seed: 0
recipe: residual
steps: 30000
wall_s: 278.7
episodes: 20 (seeds 1000-1019)
score: 0.9768
teacher: gradient
teacher_score: 0.9778
classical: gradient
classical_score: 0.9778
episode_scores:
- 0.981
- 0.9797
- 0.9247
- 0.9795
- 0.979
- 0.9925
- 0.9819
- 0.9797
- 0.9893
- 0.9815
- 0.9903
- 0.9746
- 0.9784
- 0.9858
- 0.9892
- 0.9745
- 0.9838
- 0.9794
- 0.9301
- 0.9821
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  - 25000
  - 30000
  mean_return:
  - -3523.58
  - -3470.75
  - -3509.51
  - -3464.08
  - -3425.3
  - -3540.16
  mean_score:
  - 0.9839
  - 0.9839
  - 0.9833
  - 0.9832
  - 0.983
  - 0.9828
  score_seeds: 40000-40019
  teacher_score: 0.9839
callback_episodes: 20
coils_substeps: 16
