study: finetune-collapse
variant: ent-0.001
seed: 2000
task: shaping-hier-mean
recipe: finetune
algo: sac
hyperparameters:
  ent_coef: auto_0.001
steps: 10000
wall_s: 919.4
episodes: 20 (pilot seeds 2000-2019)
score: 0.6171
reference: unchanged transfer
reference_score: 0.7067
final_ent_coef: 0.01782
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
  - 0.551
  - 0.715
  - 0.4454
  - 0.5662
  - 0.7271
  - 0.6416
  - 0.5717
  - 0.5813
