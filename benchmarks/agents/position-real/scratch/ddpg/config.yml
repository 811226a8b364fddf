MagManTask/position-real-v0:
  batch_size: 256
  buffer_size: 300000
  gamma: 0.99
  gradient_steps: 1
  learning_rate: 0.001
  learning_starts: 1000
  n_timesteps: 150000.0
  noise_std: 0.1
  noise_type: normal
  normalize: dict(norm_obs=True, norm_reward=False)
  policy: MlpPolicy
  policy_kwargs:
    net_arch:
    - 400
    - 300
  tau: 0.005
  train_freq: 1
