task: shaping-hier
algo: sac
seed: 0
recipe: residual
steps: 20000
wall_s: 817.9
episodes: 20 (seeds 1000-1019)
score: 0.9986
teacher: arrangement-planner
teacher_score: 0.9985
classical: planner
classical_score: 0.9228
episode_scores:
- 0.9985
- 0.999
- 0.9982
- 0.9987
- 0.9987
- 0.9978
- 0.9986
- 0.9982
- 0.9985
- 0.9987
- 0.9986
- 0.9988
- 0.9986
- 0.9988
- 0.9988
- 0.9988
- 0.9975
- 0.9988
- 0.9988
- 0.9987
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  mean_return:
  - -13578.08
  - -13340.34
  - -13306.76
  - -13356.43
  mean_score:
  - 0.9986
  - 0.9986
  - 0.9986
  - 0.9986
  score_seeds: 40000-40019
  teacher_score: 0.9986
callback_episodes: 20
coils_substeps: 16
