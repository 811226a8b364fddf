study: residual-jam
variant: scale-1-cost-0-pull-decay
seed: 2000
task: mixing-hier
recipe: residual
algo: ddpg
hyperparameters:
  env_wrapper:
  - magman_env.residual.ResidualAction:
      teacher: arrangement-planner
      scale: 1.0
      residual_cost: 0.0
  callback:
  - tasks.training.callbacks.ActorWarmup:
      steps: 10000
  - tasks.training.callbacks.TeacherPullDecay:
      start: 10000
      steps: 10000
steps: 30000
wall_s: 1098.5
episodes: 20 (pilot seeds 2000-2019)
score: 0.3042
reference: teacher arrangement-planner
reference_score: 0.8421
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
  - 0.8696
  - 0.8696
  - 0.8693
  - 0.4914
  - 0.3627
  - 0.2481
