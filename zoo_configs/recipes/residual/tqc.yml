# Recipe "residual" with sb3-contrib's TQC (issue 31: one shaping recipe across SAC, DDPG, TQC and CrossQ). The SAC
# entry's settings (zoo_configs/recipes/residual/sac.yml: the teacher, the residual's scale and cost, the pull,
# the warm-up, the budget, the widths) with TQC's own critic: 2 quantile critics of 25 quantiles, the top 2 of each
# dropped (sb3-contrib's defaults). Fixed before any run; the shaping task only (the other tasks' teachers are at
# their destinations: benchmarks/results/headroom.md).
MagManTask/shaping-v0:
  n_timesteps: !!float 3e4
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
  callback:
    - tasks.training.callbacks.ActorWarmup: {steps: 10000}
  normalize: "dict(norm_obs=True, norm_reward=True)"
  policy_kwargs: "dict(net_arch=[64, 64], teacher_pull=1.0)"
  env_wrapper:
    - magman_env.residual.ResidualAction: {teacher: gradient, scale: 0.1, residual_cost: 2.0}
