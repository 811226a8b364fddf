MagManTask/shaping-nodyn-v0:
  batch_size: 256
  buffer_size: 300000
  demonstrations:
    episodes: 20
    expert: planner
    grad_steps: 3000
    iterations: 12
  gamma: 0.99
  gradient_steps: 1
  learning_rate: 0.001
  learning_starts: 1000
  n_timesteps: 1000
  noise_std: 0.1
  noise_type: normal
  policy: MlpPolicy
  policy_kwargs:
    net_arch:
    - 400
    - 300
  tau: 0.005
  train_freq: 1
