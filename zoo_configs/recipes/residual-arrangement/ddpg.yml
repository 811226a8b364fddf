# Recipe "residual-arrangement" for DDPG: see sac.yml beside it; the residual recipe's DDPG shaping entry
# (zoo_configs/recipes/residual/ddpg.yml) with the planned arrangement as the teacher.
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
  noise_type: "normal"
  noise_std: 0.1
  callback:
    - tasks.training.callbacks.ActorWarmup: {steps: 10000}
  normalize: "dict(norm_obs=True, norm_reward=True)"
  policy_kwargs: "dict(net_arch=[64, 64], teacher_pull=10.0)"
  env_wrapper:
    - magman_env.residual.ResidualAction: {teacher: arrangement, scale: 0.1, residual_cost: 2.0}
