# Recipe "residual" for DDPG: see sac.yml beside it. Exploration noise in residual units.
MagManTask/shaping-v0:
  n_timesteps: !!float 1e5
  policy: "ResidualPolicy"
  learning_rate: !!float 1e-3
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
    - tasks.callbacks.ActorWarmup: {steps: 10000}
  normalize: "dict(norm_obs=True, norm_reward=True)"
  policy_kwargs: "dict(net_arch=[400, 300])"
  env_wrapper:
    - magman_env.residual.ResidualAction: {teacher: gradient, scale: 0.25, residual_cost: 2.0}
