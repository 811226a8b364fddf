# RL Baselines3 Zoo format (keyed by env id); used by `make train ALGO=tqc` and by
# `python -m rl_zoo3.train --algo tqc --env MagManTask/<task>-v0 --gym-packages tasks.catalogue.tasks`.
# TQC (sb3-contrib; Kuznetsov et al. 2020): SAC with distributional critics, each a set of quantiles, the top
# ones of the pooled critics dropped from the target to curb overestimation.
# One entry per base env (anchored), then one per catalogue task that zoo_configs/sac.yml has an RL entry for.
# Decisions (issue 31):
# - Everything SAC's entry has, unchanged (lr 3e-4, batch 256, [256, 256], UTD 1, tau 0.005, 1000 random
#   steps), so a TQC row differs from its SAC row only by the critic. RL Zoo's tqc.yml uses sb3-contrib's
#   defaults for its MuJoCo entries (lr 3e-4, batch 256, [256, 256]), which are these.
# - The distributional critic at the published defaults, written out: 2 critics of 25 quantiles, the top 2 per
#   critic dropped (RL Zoo's tqc.yml raises that to 5 only for Hopper).
# - No set-policy, DAgger or fine-tuning entries: SetPolicy and ResidualPolicy are built for SAC / TD3 / DDPG
#   only (tasks/policies/set_policy.py, tasks/policies/residual_policy.py); a task without an entry here falls back to its base
#   env's (an MLP from scratch).
MagMan/Position-v0: &tqc-position
  n_timesteps: !!float 1e5
  policy: "MlpPolicy"
  learning_rate: !!float 3e-4
  buffer_size: 300000
  batch_size: 256
  learning_starts: 1000
  gamma: 0.99
  tau: 0.005
  train_freq: 1
  gradient_steps: 1
  top_quantiles_to_drop_per_net: 2
  policy_kwargs: "dict(net_arch=[256, 256], n_critics=2, n_quantiles=25)"

MagMan/CoilForce-v0: &tqc-coil
  <<: *tqc-position

MagMan/Shaping-v0: &tqc-shaping
  <<: *tqc-position

MagMan/Mixing-v0: &tqc-mixing
  <<: *tqc-position

MagMan/Brownian-v0: &tqc-brownian
  <<: *tqc-position

# The catalogue's tasks: the same overrides as zoo_configs/sac.yml (see its comments for why).
MagManTask/position-v0:
  <<: *tqc-position
  normalize: "dict(norm_obs=True, norm_reward=False)"
MagManTask/position-precise-v0:
  <<: *tqc-position
  normalize: "dict(norm_obs=True, norm_reward=False)"
MagManTask/position-delay-v0:
  <<: *tqc-position
  normalize: "dict(norm_obs=True, norm_reward=False)"
  n_timesteps: !!float 1.5e5
MagManTask/position-novel-v0:
  <<: *tqc-position
  normalize: "dict(norm_obs=True, norm_reward=False)"
  n_timesteps: !!float 1.5e5
MagManTask/position-real-v0:
  <<: *tqc-position
  normalize: "dict(norm_obs=True, norm_reward=False)"
  n_timesteps: !!float 1.5e5
MagManTask/position-2-v0:
  <<: *tqc-position
MagManTask/position-5-v0:
  <<: *tqc-position
  normalize: "dict(norm_obs=True, norm_reward=False)"
  learning_starts: 2000
  n_timesteps: !!float 3e5
MagManTask/coil-v0:
  <<: *tqc-coil
# A contextual bandit: gamma 0, as SAC's entry.
MagManTask/coil-arena-v0:
  <<: *tqc-coil
  gamma: 0.0
  normalize: "dict(norm_obs=True, norm_reward=False)"
MagManTask/coil-arena-full-v0:
  <<: *tqc-coil
  gamma: 0.0
  normalize: "dict(norm_obs=True, norm_reward=False)"
MagManTask/shaping-v0:
  <<: *tqc-shaping
  n_timesteps: !!float 3e5
MagManTask/shaping-nodyn-v0:
  <<: *tqc-shaping
  n_timesteps: !!float 3e5
MagManTask/shaping-20-nodyn-v0:
  <<: *tqc-shaping
  learning_starts: 2000
  n_timesteps: !!float 3e5
MagManTask/shaping-variable-v0:
  <<: *tqc-shaping
  learning_starts: 2000
MagManTask/mixing-v0:
  <<: *tqc-mixing
MagManTask/mixing-nodyn-v0:
  <<: *tqc-mixing
  n_timesteps: !!float 3e5
MagManTask/mixing-20-nodyn-v0:
  <<: *tqc-mixing
  learning_starts: 2000
MagManTask/brownian-v0:
  <<: *tqc-brownian
MagManTask/brownian-coverage-v0:
  <<: *tqc-brownian
  normalize: "dict(norm_obs=True, norm_reward=False)"
  gamma: 0.95
MagManTask/shaping-hier-v0:
  <<: *tqc-shaping
  n_timesteps: !!float 5e4
MagManTask/shaping-hier-mean-v0:   # the reward the held steps' mean (the finetune recipe's task)
  <<: *tqc-shaping
  n_timesteps: !!float 5e4
MagManTask/shaping-20-hier-v0:
  <<: *tqc-shaping
  n_timesteps: !!float 5e4
MagManTask/shaping-hier-real-v0:
  <<: *tqc-shaping
  n_timesteps: !!float 5e4
MagManTask/mixing-hier-v0:
  <<: *tqc-mixing
  n_timesteps: !!float 5e4

# The variable-count tasks (VariableObjects; their set-policy and DAgger recipes are in zoo_configs/recipes/): the
# base env's settings with the flat MLP, which sees absent slots as zeros.
MagManTask/position-1to5-v0:
  <<: *tqc-position
MagManTask/shaping-5to20-nodyn-v0:
  <<: *tqc-shaping
MagManTask/shaping-5to15-nodyn-v0:
  <<: *tqc-shaping
MagManTask/mixing-4to20-nodyn-v0:
  <<: *tqc-mixing
