task: shaping
algo: crossq
seed: 1
recipe: residual
steps: 30000
wall_s: 784.3
episodes: 20 (seeds 1000-1019)
score: 0.9777
teacher: gradient
teacher_score: 0.9778
classical: gradient
classical_score: 0.9778
episode_scores:
- 0.9821
- 0.9805
- 0.9241
- 0.9816
- 0.9804
- 0.994
- 0.9826
- 0.9806
- 0.9901
- 0.9824
- 0.99
- 0.9748
- 0.9781
- 0.9864
- 0.9889
- 0.9759
- 0.9844
- 0.9801
- 0.9338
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
  - -3259.05
  - -3394.14
  - -3355.26
  - -3314.91
  - -3488.59
  - -3303.83
  mean_score:
  - 0.9861
  - 0.9861
  - 0.9857
  - 0.986
  - 0.9861
  - 0.9861
  score_seeds: 40001-40005
  teacher_score: 0.9861
callback_episodes: 5
coils_substeps: 16
