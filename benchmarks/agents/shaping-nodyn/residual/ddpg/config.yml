MagManTask/shaping-nodyn-v0:
  batch_size: 256
  buffer_size: 300000
  callback:
  - tasks.training.callbacks.ActorWarmup:
      steps: 10000
  env_wrapper:
  - magman_env.residual.ResidualAction:
      residual_cost: 2.0
      scale: 0.1
      teacher: arrangement
  gamma: 0.99
  gradient_steps: 1
  learning_rate: 0.0003
  learning_starts: 1000
  n_timesteps: 30000.0
  noise_std: 0.1
  noise_type: normal
  normalize: dict(norm_obs=True, norm_reward=True)
  policy: ResidualPolicy
  policy_kwargs:
    net_arch:
    - 64
    - 64
    teacher_pull: 10.0
  tau: 0.005
  train_freq: 1
