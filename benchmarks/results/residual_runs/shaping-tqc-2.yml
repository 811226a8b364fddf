task: shaping
algo: tqc
seed: 2
recipe: residual
steps: 30000
wall_s: 819.0
episodes: 20 (seeds 1000-1019)
score: 0.9769
teacher: gradient
teacher_score: 0.9778
classical: gradient
classical_score: 0.9778
episode_scores:
- 0.9809
- 0.979
- 0.9254
- 0.9806
- 0.98
- 0.9926
- 0.9807
- 0.9799
- 0.9893
- 0.9809
- 0.9897
- 0.9741
- 0.9783
- 0.9855
- 0.988
- 0.9757
- 0.984
- 0.9785
- 0.9307
- 0.9831
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  - 25000
  - 30000
  mean_return:
  - -3628.02
  - -3554.45
  - -3477.57
  - -3510.53
  - -3587.09
  - -3593.17
  mean_score:
  - 0.9871
  - 0.9871
  - 0.9857
  - 0.9862
  - 0.9862
  - 0.986
  score_seeds: 40002-40006
  teacher_score: 0.9871
callback_episodes: 5
coils_substeps: 16
