task: shaping
algo: crossq
seed: 0
recipe: residual
steps: 30000
wall_s: 664.0
episodes: 20 (seeds 1000-1019)
score: 0.9779
teacher: gradient
teacher_score: 0.9778
classical: gradient
classical_score: 0.9778
episode_scores:
- 0.9821
- 0.9808
- 0.9269
- 0.9813
- 0.9807
- 0.994
- 0.9831
- 0.9807
- 0.9907
- 0.9821
- 0.991
- 0.9746
- 0.9785
- 0.9866
- 0.9899
- 0.976
- 0.9847
- 0.9799
- 0.9321
- 0.9829
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  - 25000
  - 30000
  mean_return:
  - -3726.87
  - -3580.99
  - -3417.43
  - -3367.52
  - -3450.88
  - -3413.04
  mean_score:
  - 0.9871
  - 0.9871
  - 0.9867
  - 0.987
  - 0.987
  - 0.9871
  score_seeds: 40000-40004
  teacher_score: 0.9871
callback_episodes: 5
coils_substeps: 16
