task: shaping
algo: tqc
seed: 1
recipe: residual-arrangement
steps: 30000
wall_s: 523.3
episodes: 20 (seeds 1000-1019)
score: 0.9979
teacher: arrangement
teacher_score: 0.9988
classical: gradient
classical_score: 0.9778
episode_scores:
- 0.9975
- 0.9984
- 0.9976
- 0.9976
- 0.9982
- 0.9976
- 0.9984
- 0.998
- 0.9974
- 0.9977
- 0.9978
- 0.9983
- 0.9979
- 0.9981
- 0.9977
- 0.9977
- 0.9976
- 0.9979
- 0.9984
- 0.9976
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
  - -2704.09
  - -2697.85
  - -2762.16
  - -2644.81
  mean_score:
  - 0.9985
  - 0.9985
  - 0.9977
  - 0.9976
  - 0.9975
  - 0.9975
  score_seeds: 40001-40005
  teacher_score: 0.9985
callback_episodes: 5
coils_substeps: 16
