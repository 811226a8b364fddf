study: residual-reach
variant: scale-0.3
seed: 2000
task: mixing-nodyn
recipe: residual
algo: ddpg
hyperparameters:
  env_wrapper:
  - magman_env.residual.ResidualAction:
      teacher: arrangement
      scale: 0.3
      residual_cost: 2.0
steps: 30000
wall_s: 196.9
episodes: 20 (pilot seeds 2000-2019)
score: 0.8731
reference: teacher arrangement
reference_score: 0.8731
final_ent_coef: null
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  - 25000
  - 30000
  mean_score:
  - 0.8691
  - 0.8691
  - 0.869
  - 0.869
  - 0.8691
  - 0.8691
