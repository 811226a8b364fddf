task: shaping
algo: ddpg
seed: 2
recipe: residual-arrangement
steps: 30000
wall_s: 188.2
episodes: 20 (seeds 1000-1019)
score: 0.9984
teacher: arrangement
teacher_score: 0.9988
classical: gradient
classical_score: 0.9778
episode_scores:
- 0.9985
- 0.9987
- 0.9988
- 0.998
- 0.998
- 0.9981
- 0.9987
- 0.9984
- 0.9979
- 0.9979
- 0.9983
- 0.9985
- 0.999
- 0.9987
- 0.9985
- 0.9986
- 0.9976
- 0.9987
- 0.9985
- 0.9985
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  - 25000
  - 30000
  mean_return:
  - -2750.35
  - -2748.18
  - -2750.44
  - -2761.46
  - -2749.43
  - -2787.4
  mean_score:
  - 0.9986
  - 0.9986
  - 0.9984
  - 0.9983
  - 0.9983
  - 0.9982
  score_seeds: 40002-40006
  teacher_score: 0.9986
callback_episodes: 5
coils_substeps: 16
