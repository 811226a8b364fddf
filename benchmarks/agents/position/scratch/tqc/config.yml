MagManTask/position-v0:
  batch_size: 256
  buffer_size: 300000
  gamma: 0.99
  gradient_steps: 1
  learning_rate: 0.0003
  learning_starts: 1000
  n_timesteps: 100000.0
  normalize: dict(norm_obs=True, norm_reward=False)
  policy: MlpPolicy
  policy_kwargs:
    n_critics: 2
    n_quantiles: 25
    net_arch:
    - 256
    - 256
  tau: 0.005
  top_quantiles_to_drop_per_net: 2
  train_freq: 1
