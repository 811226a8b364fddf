# Recipe "residual-arrangement" (issue 29; tasks/catalogue/recipes.py): the residual recipe
# (zoo_configs/recipes/residual/, whose header explains each key) on shaping's best classical controller, the
# planned arrangement (ArrangementController: 0.999 on the held-out seeds 1000-1019, against the gradient flow's
# 0.978, the residual recipe's teacher there; benchmarks/results/residual_best_classical.yml). Everything else is
# the residual recipe's shaping entry, unchanged, so the two rows differ in the teacher only.
# `make train TASK=shaping RECIPE=residual-arrangement` reads it (rl_zoo3 too, with the residual recipe's
# --gym-packages).
MagManTask/shaping-v0:
  n_timesteps: !!float 3e4
  policy: "ResidualPolicy"
  learning_rate: !!float 3e-4
  buffer_size: 300000
  batch_size: 256
  learning_starts: 1000
  gamma: 0.99
  tau: 0.005
  train_freq: 1
  gradient_steps: 1
  ent_coef: "auto_0.01"
  callback:
    - tasks.training.callbacks.ActorWarmup: {steps: 10000}
  normalize: "dict(norm_obs=True, norm_reward=True)"
  policy_kwargs: "dict(net_arch=[64, 64], teacher_pull=1.0)"
  env_wrapper:
    - magman_env.residual.ResidualAction: {teacher: arrangement, scale: 0.1, residual_cost: 2.0}
