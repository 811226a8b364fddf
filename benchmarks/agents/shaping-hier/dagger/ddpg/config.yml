MagManTask/shaping-hier-v0:
  batch_size: 256
  buffer_size: 300000
  demonstrations:
    episodes: 20
    expert: planner
    grad_steps: 2000
    iterations: 6
  gamma: 0.99
  gradient_steps: 1
  learning_rate: 0.001
  learning_starts: 1000
  n_timesteps: 100
  noise_std: 0.1
  noise_type: normal
  policy: SetPolicy
  policy_kwargs:
    net_arch:
    - 400
    - 300
  tau: 0.005
  train_freq: 1
  trained_agent: benchmarks/agents/shaping-nodyn/dagger/ddpg
