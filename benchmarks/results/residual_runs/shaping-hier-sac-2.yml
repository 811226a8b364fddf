task: shaping-hier
algo: sac
seed: 2
recipe: residual
steps: 20000
wall_s: 1046.1
episodes: 20 (seeds 1000-1019)
score: 0.9985
teacher: arrangement-planner
teacher_score: 0.9985
classical: planner
classical_score: 0.9228
episode_scores:
- 0.9987
- 0.9988
- 0.9984
- 0.9987
- 0.9987
- 0.9976
- 0.9987
- 0.9981
- 0.9985
- 0.9987
- 0.9986
- 0.9987
- 0.9987
- 0.9988
- 0.9981
- 0.9986
- 0.9976
- 0.9979
- 0.9987
- 0.9985
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  mean_return:
  - -13354.95
  - -12536.26
  - -13156.96
  - -13528.45
  mean_score:
  - 0.9985
  - 0.9985
  - 0.9985
  - 0.9984
  score_seeds: 40002-40006
  teacher_score: 0.9985
