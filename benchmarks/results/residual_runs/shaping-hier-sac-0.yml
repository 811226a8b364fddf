task: shaping-hier
algo: sac
seed: 0
recipe: residual
steps: 20000
wall_s: 874.0
episodes: 20 (seeds 1000-1019)
score: 0.9986
teacher: arrangement-planner
teacher_score: 0.9985
classical: planner
classical_score: 0.9228
episode_scores:
- 0.9987
- 0.999
- 0.9985
- 0.9987
- 0.9987
- 0.9975
- 0.9987
- 0.9982
- 0.9985
- 0.9987
- 0.9986
- 0.9988
- 0.9986
- 0.9988
- 0.9988
- 0.9988
- 0.9983
- 0.9988
- 0.9987
- 0.9987
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  mean_return:
  - -14087.4
  - -13669.31
  - -13459.63
  - -13319.67
