# Recipe "residual-gated" (issue 29; tasks/catalogue/recipes.py): the residual recipe (zoo_configs/recipes/residual/,
# its comments) with the deterministic action Q-filtered, q_gate=True (tasks/policies/residual_policy.py): the
# residual is played only where the critics rate it above the teacher's own action. Everything else as the residual
# recipe's entry for the task; the training is the same floats (the gate filters predict(deterministic=True) only).
MagManTask/shaping-hier-real-v0:
  n_timesteps: !!float 2e4   # 20,000 decisions (200,000 control steps), as the residual recipe's
  policy: "ResidualPolicy"
  learning_rate: !!float 3e-4
  buffer_size: 300000
  batch_size: 256
  learning_starts: 1000
  gamma: 0.99
  tau: 0.005
  train_freq: 1
  gradient_steps: 1
  noise_type: "normal"
  noise_std: 0.1
  callback:
    - tasks.training.callbacks.ActorWarmup: {steps: 10000}
  normalize: "dict(norm_obs=True, norm_reward=True)"
  policy_kwargs: "dict(net_arch=[64, 64], teacher_pull=10.0, q_gate=True)"
  env_wrapper:
    - magman_env.residual.ResidualAction: {teacher: arrangement-planner, scale: 0.1, residual_cost: 2.0}
