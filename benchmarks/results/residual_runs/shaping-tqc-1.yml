task: shaping
algo: tqc
seed: 1
recipe: residual
steps: 30000
wall_s: 877.0
episodes: 20 (seeds 1000-1019)
score: 0.9771
teacher: gradient
teacher_score: 0.9778
classical: gradient
classical_score: 0.9778
episode_scores:
- 0.9809
- 0.9797
- 0.9239
- 0.9803
- 0.9797
- 0.9935
- 0.9825
- 0.98
- 0.9901
- 0.9822
- 0.9901
- 0.9742
- 0.9785
- 0.9859
- 0.9885
- 0.9768
- 0.9846
- 0.9783
- 0.9297
- 0.9825
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  - 25000
  - 30000
  mean_return:
  - -3259.05
  - -3394.14
  - -3370.41
  - -3341.14
  - -3535.59
  - -3326.77
  mean_score:
  - 0.9861
  - 0.9861
  - 0.9849
  - 0.9848
  - 0.9851
  - 0.985
  score_seeds: 40001-40005
  teacher_score: 0.9861
callback_episodes: 5
coils_substeps: 16
