study: residual-parts
variant: pull-decay
seed: 2000
task: mixing-nodyn
recipe: residual
algo: ddpg
hyperparameters:
  callback:
  - tasks.training.callbacks.ActorWarmup:
      steps: 10000
  - tasks.training.callbacks.TeacherPullDecay:
      start: 10000
      steps: 10000
steps: 30000
wall_s: 268.2
episodes: 20 (pilot seeds 2000-2019)
score: 0.8716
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
  - 0.8663
  - 0.866
  - 0.864
