MagManTask/position-v0:
  batch_size: 256
  buffer_size: 300000
  gamma: 0.99
  gradient_steps: 1
  learning_rate: 0.001
  learning_starts: 1000
  n_timesteps: 100000.0
  normalize: dict(norm_obs=True, norm_reward=False)
  policy: MlpPolicy
  policy_delay: 3
  policy_kwargs:
    net_arch:
      pi:
      - 256
      - 256
      qf:
      - 256
      - 256
  train_freq: 1
