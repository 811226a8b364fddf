task: shaping
algo: tqc
seed: 2
recipe: residual-arrangement
steps: 30000
wall_s: 511.6
episodes: 20 (seeds 1000-1019)
score: 0.9977
teacher: arrangement
teacher_score: 0.9988
classical: gradient
classical_score: 0.9778
episode_scores:
- 0.9976
- 0.9979
- 0.9972
- 0.998
- 0.9976
- 0.9976
- 0.9985
- 0.9978
- 0.9972
- 0.9975
- 0.9974
- 0.9982
- 0.9986
- 0.9979
- 0.9976
- 0.9969
- 0.9974
- 0.9975
- 0.9976
- 0.9975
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
  - -2763.59
  - -2807.78
  - -2786.06
  - -2829.47
  mean_score:
  - 0.9986
  - 0.9986
  - 0.9978
  - 0.9979
  - 0.9977
  - 0.9971
  score_seeds: 40002-40006
  teacher_score: 0.9986
callback_episodes: 5
coils_substeps: 16
