task: shaping
algo: crossq
seed: 2
recipe: residual
steps: 30000
wall_s: 486.6
episodes: 20 (seeds 1000-1019)
score: 0.9779
teacher: gradient
teacher_score: 0.9778
classical: gradient
classical_score: 0.9778
episode_scores:
- 0.9823
- 0.9812
- 0.9244
- 0.9812
- 0.9811
- 0.9937
- 0.9832
- 0.9806
- 0.9912
- 0.9821
- 0.9915
- 0.9752
- 0.9785
- 0.9872
- 0.99
- 0.9767
- 0.9848
- 0.9795
- 0.9298
- 0.9839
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
  - -3458.06
  - -3467.36
  - -3558.85
  - -3581.27
  mean_score:
  - 0.9871
  - 0.9871
  - 0.9867
  - 0.9868
  - 0.9867
  - 0.9871
  score_seeds: 40002-40006
  teacher_score: 0.9871
callback_episodes: 5
coils_substeps: 16
