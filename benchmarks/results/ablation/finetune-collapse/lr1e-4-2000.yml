study: finetune-collapse
variant: lr1e-4
seed: 2000
task: shaping-hier-mean
recipe: finetune
algo: sac
hyperparameters:
  learning_rate: 0.0001
steps: 10000
wall_s: 499.5
episodes: 20 (pilot seeds 2000-2019)
score: 0.6042
reference: unchanged transfer
reference_score: 0.7067
final_ent_coef: 0.11482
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
  - 0.5834
  - 0.5421
  - 0.5905
  - 0.6845
  - 0.594
  - 0.6293
  - 0.4863
  - 0.7258
