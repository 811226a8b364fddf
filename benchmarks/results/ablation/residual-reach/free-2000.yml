study: residual-reach
variant: free
seed: 2000
task: mixing-nodyn
recipe: residual
algo: ddpg
hyperparameters:
  env_wrapper:
  - magman_env.residual.ResidualAction:
      teacher: arrangement
      scale: 0.3
      residual_cost: 0.0
  policy_kwargs: dict(net_arch=[64, 64], teacher_pull=0.0)
steps: 30000
wall_s: 204.8
episodes: 20 (pilot seeds 2000-2019)
score: 0.8605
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
  - 0.8527
  - 0.8676
  - 0.844
  - 0.8442
