task: mixing
algo: ddpg
seed: 2
recipe: residual
steps: 30000
wall_s: 457.3
episodes: 20 (seeds 1000-1019)
score: 0.88
teacher: arrangement
teacher_score: 0.8798
classical: gradient
classical_score: 0.7724
episode_scores:
- 0.8696
- 0.8821
- 0.8916
- 0.8932
- 0.8631
- 0.8697
- 0.8914
- 0.8897
- 0.8647
- 0.8758
- 0.8777
- 0.8544
- 0.8724
- 0.8938
- 0.878
- 0.8881
- 0.903
- 0.8618
- 0.8973
- 0.8836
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
  - -1955.32
  - -1991.71
  - -1960.49
  - -1968.0
  mean_score:
  - 0.8742
  - 0.8742
  - 0.8743
  - 0.874
  - 0.8739
  - 0.8739
  score_seeds: 40002-40021
  teacher_score: 0.8742
callback_episodes: 20
coils_substeps: 16
