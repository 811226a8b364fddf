task: mixing
algo: sac
seed: 2
recipe: residual
steps: 30000
wall_s: 697.6
episodes: 20 (seeds 1000-1019)
score: 0.8758
teacher: arrangement
teacher_score: 0.8798
classical: gradient
classical_score: 0.7724
episode_scores:
- 0.8663
- 0.8787
- 0.8928
- 0.883
- 0.8531
- 0.8625
- 0.8907
- 0.8879
- 0.8563
- 0.8739
- 0.8723
- 0.8459
- 0.8683
- 0.8916
- 0.8835
- 0.8846
- 0.9002
- 0.8552
- 0.8981
- 0.8712
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  - 25000
  - 30000
  mean_return:
  - -1964.84
  - -1943.07
  - -1970.37
  - -2003.99
  - -1973.63
  - -1986.47
  mean_score:
  - 0.8742
  - 0.8742
  - 0.872
  - 0.87
  - 0.8691
  - 0.8687
  score_seeds: 40002-40021
  teacher_score: 0.8742
callback_episodes: 20
coils_substeps: 16
