MagManTask/shaping-hier-mean-v0:
  actor_warmup: 2000
  batch_size: 256
  buffer_size: 300000
  gamma: 0.99
  gradient_steps: 1
  learning_rate: 0.0003
  learning_starts: 200
  n_timesteps: 10000.0
  policy: MlpPolicy
  policy_kwargs:
    net_arch:
    - 256
    - 256
  tau: 0.005
  train_freq: 1
  trained_agent: benchmarks/agents/shaping-nodyn/scratch/sac
