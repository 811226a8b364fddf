task: shaping
algo: sac
seed: 1
recipe: residual
steps: 30000
wall_s: 387.1
episodes: 20 (seeds 1000-1019)
score: 0.9759
teacher: gradient
teacher_score: 0.9778
classical: gradient
classical_score: 0.9778
episode_scores:
- 0.9791
- 0.9777
- 0.9263
- 0.9793
- 0.9795
- 0.9922
- 0.9821
- 0.9782
- 0.9878
- 0.9818
- 0.9891
- 0.9723
- 0.9783
- 0.9834
- 0.9871
- 0.9743
- 0.9822
- 0.9763
- 0.929
- 0.9822
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  - 25000
  - 30000
  mean_return:
  - -3327.27
  - -3504.63
  - -3447.8
  - -3422.99
  - -3393.67
  - -3356.93
  mean_score:
  - 0.9833
  - 0.9833
  - 0.9811
  - 0.9808
  - 0.9805
  - 0.9803
  score_seeds: 40001-40020
  teacher_score: 0.9833
callback_episodes: 20
coils_substeps: 16
