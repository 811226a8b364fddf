MagManTask/mixing-hier-v0:
  batch_size: 256
  buffer_size: 300000
  demonstrations:
    episodes: 20
    expert: planner
    grad_steps: 2000
    iterations: 6
  gamma: 0.99
  gradient_steps: 1
  learning_rate: 0.0003
  learning_starts: 1000
  n_timesteps: 100
  policy: SetPolicy
  policy_kwargs:
    net_arch:
    - 64
    - 64
    pooling: pairs
  tau: 0.005
  train_freq: 1
  trained_agent: benchmarks/agents/mixing-nodyn/dagger-pairs/sac
