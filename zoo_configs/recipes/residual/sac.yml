# Recipe "residual" (issue 29; tasks/catalogue/recipes.py): the task's classical teacher plus a learned residual.
# RL Baselines3 Zoo format, keyed by the task's id; `make train TASK=<task> RECIPE=residual` and
# `python -m rl_zoo3.train --env MagManTask/<task>-v0 --conf-file zoo_configs/recipes/residual/sac.yml
#  --gym-packages tasks.catalogue.tasks tasks.policies.residual_policy tasks.policies.set_policy` read the same entry (the two policy
#  modules add ResidualPolicy and SetPolicy to SB3's policy names; the catalogue alone registers the tasks).
# - env_wrapper: magman_env.residual.ResidualAction runs the teacher inside the env: the action is the teacher's
#   plus scale x half-range x r, r in [-1, 1]; residual_cost c subtracts c x mean(r^2) from each reward.
# - policy ResidualPolicy (tasks/policies/residual_policy.py): the actor starts at r = 0 (the teacher exactly), SAC's
#   std at 0.3 of the residual range; teacher_pull 1.0 adds 1.0 x mean(r^2) to the actor's loss (TD3+BC's pull
#   toward the teacher; without it SAC pilots on seed 2000 fell 30 % in return within 5k steps of the warm-up).
# - callback ActorWarmup (tasks/training/callbacks.py): the actor is held at the teacher while the critics learn its
#   value (the zoo key `callback`, so rl_zoo3.train runs it too).
# - ent_coef auto from 0.01, not SB3's 1.0 (a near-deterministic start).
# - normalize obs and reward: the shaping reward is about -16 per step, its returns about -3,000.
MagManTask/shaping-v0: &sac-residual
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

# Mixing 5 + 5 (forces-mode dynamics, and without dynamics) on the planned arrangement (ArrangementController).
MagManTask/mixing-v0:
  <<: *sac-residual
  env_wrapper:
    - magman_env.residual.ResidualAction: {teacher: arrangement, scale: 0.1, residual_cost: 2.0}
MagManTask/mixing-nodyn-v0:
  <<: *sac-residual
  env_wrapper:
    - magman_env.residual.ResidualAction: {teacher: arrangement, scale: 0.1, residual_cost: 2.0}
# Shaping without dynamics on the planned arrangement, the task's best classical controller on the pilot seeds
# (2000-2019: ArrangementController 0.999, the gradient flow 0.980; `make baseline TASK=shaping-nodyn FIRST_SEED=2000
# CONTROLLER=...`); everything else as shaping's entry.
MagManTask/shaping-nodyn-v0:
  <<: *sac-residual
  env_wrapper:
    - magman_env.residual.ResidualAction: {teacher: arrangement, scale: 0.1, residual_cost: 2.0}
# Through the planner hierarchy (coils mode, dynamics; one step = one decision held 10 control steps), on the
# planned arrangement as a planner (ArrangementPlanner; seeds 2000-2002: shaping-hier 0.999 against the
# gradient-flow planner's 0.932, shaping-hier-real 0.976 against 0.898, mixing-hier 0.861 against 0.682).
MagManTask/shaping-hier-v0:
  <<: *sac-residual
  n_timesteps: !!float 2e4   # 20,000 decisions (200,000 control steps): the benchmark's budget here
  env_wrapper:
    - magman_env.residual.ResidualAction: {teacher: arrangement-planner, scale: 0.1, residual_cost: 2.0}
MagManTask/shaping-hier-real-v0:
  <<: *sac-residual
  n_timesteps: !!float 2e4   # 20,000 decisions (200,000 control steps): the benchmark's budget here
  env_wrapper:
    - magman_env.residual.ResidualAction: {teacher: arrangement-planner, scale: 0.1, residual_cost: 2.0}
MagManTask/mixing-hier-v0:
  <<: *sac-residual
  env_wrapper:
    - magman_env.residual.ResidualAction: {teacher: arrangement-planner, scale: 0.1, residual_cost: 2.0}
# 20 balls through the hierarchy (issue 29's row "shaping, 20 balls, coils-mode dynamics"): the arrangement
# planner scored 0.993 on seeds 2000-2002.
MagManTask/shaping-20-hier-v0:
  <<: *sac-residual
  n_timesteps: !!float 2e4   # 20,000 decisions, as shaping-hier
  env_wrapper:
    - magman_env.residual.ResidualAction: {teacher: arrangement-planner, scale: 0.1, residual_cost: 2.0}
