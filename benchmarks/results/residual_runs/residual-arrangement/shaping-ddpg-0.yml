task: shaping
algo: ddpg
seed: 0
recipe: residual-arrangement
steps: 30000
wall_s: 230.3
episodes: 20 (seeds 1000-1019)
score: 0.9985
teacher: arrangement
teacher_score: 0.9988
classical: gradient
classical_score: 0.9778
episode_scores:
- 0.9985
- 0.9989
- 0.9987
- 0.9985
- 0.9985
- 0.9981
- 0.9986
- 0.9984
- 0.9984
- 0.9984
- 0.9985
- 0.9983
- 0.9987
- 0.9987
- 0.9985
- 0.9987
- 0.9983
- 0.9986
- 0.9988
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
  - -2878.99
  - -2797.32
  - -2752.15
  - -2696.9
  - -2722.7
  - -2693.63
  mean_score:
  - 0.9985
  - 0.9985
  - 0.9984
  - 0.9983
  - 0.9982
  - 0.9982
  score_seeds: 40000-40004
  teacher_score: 0.9985
callback_episodes: 5
coils_substeps: 16
