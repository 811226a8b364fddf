MagManTask/position-1to5-v0:
  batch_size: 256
  buffer_size: 300000
  demonstrations:
    episodes: 20
    expert: pid
    grad_steps: 3000
    iterations: 10
  gamma: 0.99
  gradient_steps: 1
  learning_rate: 0.0003
  learning_starts: 1000
  n_timesteps: 1000
  policy: SetPolicy
  policy_kwargs:
    net_arch:
    - 64
    - 64
  tau: 0.005
  train_freq: 1
