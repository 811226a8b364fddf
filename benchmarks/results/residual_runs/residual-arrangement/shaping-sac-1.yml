task: shaping
algo: sac
seed: 1
recipe: residual-arrangement
steps: 30000
wall_s: 317.6
episodes: 20 (seeds 1000-1019)
score: 0.9972
teacher: arrangement
teacher_score: 0.9988
classical: gradient
classical_score: 0.9778
episode_scores:
- 0.9973
- 0.9979
- 0.9974
- 0.9956
- 0.9971
- 0.9965
- 0.9975
- 0.9974
- 0.9966
- 0.9965
- 0.9962
- 0.9978
- 0.998
- 0.9973
- 0.9969
- 0.9968
- 0.9971
- 0.9982
- 0.9981
- 0.9972
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  - 25000
  - 30000
  mean_return:
  - -2634.42
  - -2706.45
  - -2706.21
  - -2718.38
  - -2771.59
  - -2652.42
  mean_score:
  - 0.9985
  - 0.9985
  - 0.9973
  - 0.997
  - 0.997
  - 0.997
  score_seeds: 40001-40005
  teacher_score: 0.9985
callback_episodes: 5
coils_substeps: 16
