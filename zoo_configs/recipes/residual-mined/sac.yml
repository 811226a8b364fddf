# Recipe "residual-mined" for SAC: see ddpg.yml beside it. Decision: the DDPG pilot's settings carried over as
# they are, without a SAC pilot (jam starts for half the episodes, the residual of the whole reach, residual cost
# 2, Ornstein-Uhlenbeck noise of std 0.3 added to SAC's own sampled actions, 60,000 decisions); the rest is the
# residual recipe's SAC entry (pull 1, entropy weight learned from 0.01).
MagManTask/mixing-hier-v0:
  n_timesteps: !!float 6e4
  policy: "ResidualPolicy"
  learning_rate: !!float 3e-4
  buffer_size: 300000
  batch_size: 256
  learning_starts: 1000
  gamma: 0.99
  tau: 0.005
  train_freq: 1
  gradient_steps: 1
  ent_coef: "auto_0.01"
  noise_type: "ornstein-uhlenbeck"
  noise_std: 0.3
  callback:
    - tasks.training.callbacks.ActorWarmup: {steps: 10000}
  normalize: "dict(norm_obs=True, norm_reward=True)"
  policy_kwargs: "dict(net_arch=[64, 64], teacher_pull=1.0)"
  env_wrapper:
    - magman_env.wrappers.ReplayStarts:
        seeds: [200024, 200036, 200046, 200063, 200073, 200074, 200077, 200096, 200117, 200125, 200126, 200134,
                200140, 200146, 200147, 200148, 200151, 200157, 200169, 200176, 200178, 200179, 200183, 200225,
                200243, 200266, 200270, 200285]
        share: 0.5
    - magman_env.residual.ResidualAction: {teacher: arrangement-planner, scale: 1.0, residual_cost: 2.0}
