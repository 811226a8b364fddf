task: shaping
algo: sac
seed: 0
recipe: residual
steps: 30000
wall_s: 734.9
episodes: 20 (seeds 1000-1019)
score: 0.976
teacher: gradient
teacher_score: 0.9778
classical: gradient
classical_score: 0.9778
episode_scores:
- 0.9805
- 0.9791
- 0.9209
- 0.9783
- 0.9787
- 0.9925
- 0.9807
- 0.9794
- 0.9864
- 0.9797
- 0.9902
- 0.9748
- 0.9786
- 0.9823
- 0.9879
- 0.9744
- 0.9853
- 0.9791
- 0.9296
- 0.9821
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
  - -3455.76
  - -3389.19
  - -3495.89
  - -3462.73
