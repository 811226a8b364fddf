task: shaping-hier
algo: sac
seed: 2
recipe: residual
steps: 20000
wall_s: 656.8
episodes: 20 (seeds 1000-1019)
score: 0.9985
teacher: arrangement-planner
teacher_score: 0.9985
classical: planner
classical_score: 0.9228
episode_scores:
- 0.9987
- 0.9989
- 0.9985
- 0.9987
- 0.9987
- 0.9976
- 0.9987
- 0.9981
- 0.9985
- 0.9977
- 0.9986
- 0.9988
- 0.9985
- 0.9986
- 0.9988
- 0.9988
- 0.998
- 0.9988
- 0.9987
- 0.9988
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  mean_return:
  - -13361.86
  - -13727.68
  - -13235.81
  - -13601.71
  mean_score:
  - 0.9986
  - 0.9986
  - 0.9986
  - 0.9986
  score_seeds: 40002-40021
  teacher_score: 0.9986
callback_episodes: 20
coils_substeps: 16
