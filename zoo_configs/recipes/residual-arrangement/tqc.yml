# Recipe "residual-arrangement" with sb3-contrib's TQC: the residual recipe's TQC shaping entry
# (zoo_configs/recipes/residual/tqc.yml, whose header gives its settings) with the planned arrangement as the
# teacher (see sac.yml beside it); everything else unchanged.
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
