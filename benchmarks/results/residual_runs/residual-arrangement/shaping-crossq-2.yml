task: shaping
algo: crossq
seed: 2
recipe: residual-arrangement
steps: 30000
wall_s: 391.5
episodes: 20 (seeds 1000-1019)
score: 0.9983
teacher: arrangement
teacher_score: 0.9988
classical: gradient
classical_score: 0.9778
episode_scores:
- 0.9984
- 0.9985
- 0.9984
- 0.9975
- 0.9985
- 0.9978
- 0.9987
- 0.9983
- 0.9983
- 0.9979
- 0.9981
- 0.9982
- 0.9987
- 0.9986
- 0.9979
- 0.9984
- 0.9973
- 0.9984
- 0.9984
- 0.9987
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
  - -2747.53
  - -2769.29
  - -2761.98
  - -2792.27
  mean_score:
  - 0.9986
  - 0.9986
  - 0.9978
  - 0.9982
  - 0.9981
  - 0.9981
  score_seeds: 40002-40006
  teacher_score: 0.9986
callback_episodes: 5
coils_substeps: 16
