task: shaping
algo: sac
seed: 0
recipe: residual
steps: 30000
wall_s: 413.6
episodes: 20 (seeds 1000-1019)
score: 0.9762
teacher: gradient
teacher_score: 0.9778
classical: gradient
classical_score: 0.9778
episode_scores:
- 0.9797
- 0.9794
- 0.9243
- 0.9801
- 0.9783
- 0.9924
- 0.9817
- 0.9784
- 0.9899
- 0.9805
- 0.989
- 0.9749
- 0.978
- 0.9836
- 0.9863
- 0.9752
- 0.9825
- 0.9791
- 0.9298
- 0.981
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  - 25000
  - 30000
  mean_return:
  - -3523.58
  - -3470.75
  - -3517.6
  - -3484.44
  - -3410.53
  - -3558.52
  mean_score:
  - 0.9839
  - 0.9839
  - 0.9821
  - 0.9823
  - 0.9822
  - 0.9821
  score_seeds: 40000-40019
  teacher_score: 0.9839
callback_episodes: 20
coils_substeps: 16
