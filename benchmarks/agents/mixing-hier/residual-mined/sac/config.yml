MagManTask/mixing-hier-v0:
  batch_size: 256
  buffer_size: 300000
  callback:
  - tasks.training.callbacks.ActorWarmup:
      steps: 10000
  ent_coef: auto_0.01
  env_wrapper:
  - magman_env.wrappers.ReplayStarts:
      seeds:
      - 200024
      - 200036
      - 200046
      - 200063
      - 200073
      - 200074
      - 200077
      - 200096
      - 200117
      - 200125
      - 200126
      - 200134
      - 200140
      - 200146
      - 200147
      - 200148
      - 200151
      - 200157
      - 200169
      - 200176
      - 200178
      - 200179
      - 200183
      - 200225
      - 200243
      - 200266
      - 200270
      - 200285
      share: 0.5
  - magman_env.residual.ResidualAction:
      residual_cost: 2.0
      scale: 1.0
      teacher: arrangement-planner
  gamma: 0.99
  gradient_steps: 1
  learning_rate: 0.0003
  learning_starts: 1000
  n_timesteps: 60000.0
  noise_std: 0.3
  noise_type: ornstein-uhlenbeck
  normalize: dict(norm_obs=True, norm_reward=True)
  policy: ResidualPolicy
  policy_kwargs:
    net_arch:
    - 64
    - 64
    teacher_pull: 1.0
  tau: 0.005
  train_freq: 1
