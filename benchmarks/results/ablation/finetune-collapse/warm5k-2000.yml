study: finetune-collapse
variant: warm5k
seed: 2000
task: shaping-hier-mean
recipe: finetune
algo: sac
hyperparameters:
  actor_warmup: 5000
steps: 10000
wall_s: 877.2
episodes: 20 (pilot seeds 2000-2019)
score: 0.7048
reference: unchanged transfer
reference_score: 0.7067
final_ent_coef: 0.13464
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
  - 0.701
  - 0.701
  - 0.701
  - 0.6102
  - 0.5332
  - 0.5547
  - 0.6336
  - 0.7019
