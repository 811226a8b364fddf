task: mixing
algo: sac
seed: 0
recipe: residual
steps: 30000
wall_s: 782.2
episodes: 20 (seeds 1000-1019)
score: 0.8771
teacher: arrangement
teacher_score: 0.8798
classical: gradient
classical_score: 0.7724
episode_scores:
- 0.8723
- 0.889
- 0.8828
- 0.8944
- 0.8558
- 0.8607
- 0.8869
- 0.884
- 0.8654
- 0.8795
- 0.8709
- 0.8465
- 0.8779
- 0.8917
- 0.8738
- 0.8773
- 0.9008
- 0.8585
- 0.8972
- 0.8776
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  - 25000
  - 30000
  mean_return:
  - -1960.5
  - -1932.45
  - -1973.87
  - -1991.52
  - -1955.73
  - -1970.2
  mean_score:
  - 0.8729
  - 0.8729
  - 0.8675
  - 0.8682
  - 0.8691
  - 0.8674
  score_seeds: 40000-40019
  teacher_score: 0.8729
callback_episodes: 20
coils_substeps: 16
