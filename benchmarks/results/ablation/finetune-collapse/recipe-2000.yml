study: finetune-collapse
variant: recipe
seed: 2000
task: shaping-hier-mean
recipe: finetune
algo: sac
hyperparameters: {}
steps: 10000
wall_s: 1725.8
episodes: 20 (pilot seeds 2000-2019)
score: 0.6911
reference: unchanged transfer
reference_score: 0.7067
final_ent_coef: 0.14374
curve:
  timesteps:
  - 1000
  - 2000
  - 3000
  - 4000
  - 5000
  - 6000
  - 7000
  - 8000
  - 9000
  - 10000
  mean_score:
  - 0.701
  - 0.701
  - 0.5875
  - 0.5992
  - 0.7042
  - 0.6229
  - 0.6479
  - 0.6588
  - 0.6982
  - 0.5857
