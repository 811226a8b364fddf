# Recipe "residual" for DDPG: see sac.yml beside it. Exploration noise in residual units.
# Decision (pilot on seed 2000): learning rate 3e-4 and teacher_pull 10. With DDPG's 1e-3 and a pull of 1 (the
# SAC recipe's), seed 0's periodic evaluations fell from -3,580 to -5,800 within 15k steps of the warm-up (kept
# in the ablation of benchmarks/results/residual.md); with these, the pilot stayed at the teacher's -3,330.
MagManTask/shaping-v0: &ddpg-residual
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
  noise_type: "normal"
  noise_std: 0.1
  callback:
    - tasks.training.callbacks.ActorWarmup: {steps: 10000}
  normalize: "dict(norm_obs=True, norm_reward=True)"
  policy_kwargs: "dict(net_arch=[64, 64], teacher_pull=10.0)"
  env_wrapper:
    - magman_env.residual.ResidualAction: {teacher: gradient, scale: 0.1, residual_cost: 2.0}

# Mixing 5 + 5 (forces-mode dynamics, and without dynamics) on the planned arrangement (ArrangementController).
MagManTask/mixing-v0:
  <<: *ddpg-residual
  env_wrapper:
    - magman_env.residual.ResidualAction: {teacher: arrangement, scale: 0.1, residual_cost: 2.0}
MagManTask/mixing-nodyn-v0:
  <<: *ddpg-residual
  env_wrapper:
    - magman_env.residual.ResidualAction: {teacher: arrangement, scale: 0.1, residual_cost: 2.0}
# Shaping without dynamics on the planned arrangement, the task's best classical controller on the pilot seeds
# (2000-2019: ArrangementController 0.999, the gradient flow 0.980; `make baseline TASK=shaping-nodyn FIRST_SEED=2000
# CONTROLLER=...`); everything else as shaping's entry.
MagManTask/shaping-nodyn-v0:
  <<: *ddpg-residual
  env_wrapper:
    - magman_env.residual.ResidualAction: {teacher: arrangement, scale: 0.1, residual_cost: 2.0}
# Through the planner hierarchy (coils mode, dynamics; one step = one decision held 10 control steps), on the
# planned arrangement as a planner (ArrangementPlanner; seeds 2000-2002: shaping-hier 0.999 against the
# gradient-flow planner's 0.932, shaping-hier-real 0.976 against 0.898, mixing-hier 0.861 against 0.682).
MagManTask/shaping-hier-v0:
  <<: *ddpg-residual
  n_timesteps: !!float 2e4   # 20,000 decisions (200,000 control steps): the benchmark's budget here
  env_wrapper:
    - magman_env.residual.ResidualAction: {teacher: arrangement-planner, scale: 0.1, residual_cost: 2.0}
MagManTask/shaping-hier-real-v0:
  <<: *ddpg-residual
  n_timesteps: !!float 2e4   # 20,000 decisions (200,000 control steps): the benchmark's budget here
  env_wrapper:
    - magman_env.residual.ResidualAction: {teacher: arrangement-planner, scale: 0.1, residual_cost: 2.0}
MagManTask/mixing-hier-v0:
  <<: *ddpg-residual
  env_wrapper:
    - magman_env.residual.ResidualAction: {teacher: arrangement-planner, scale: 0.1, residual_cost: 2.0}
# 20 balls through the hierarchy (issue 29's row "shaping, 20 balls, coils-mode dynamics"): the arrangement
# planner scored 0.993 on seeds 2000-2002.
MagManTask/shaping-20-hier-v0:
  <<: *ddpg-residual
  n_timesteps: !!float 2e4   # 20,000 decisions, as shaping-hier
  env_wrapper:
    - magman_env.residual.ResidualAction: {teacher: arrangement-planner, scale: 0.1, residual_cost: 2.0}
