# RL Baselines3 Zoo format (keyed by env id); used by `make train ALGO=crossq` and by
# `python -m rl_zoo3.train --algo crossq --env MagManTask/<task>-v0 --gym-packages tasks.catalogue.tasks`.
# CrossQ (sb3-contrib; Bhatt et al., ICLR 2024): SAC without target networks, batch renormalisation in actor and
# critics (current and next state-action pairs through the critic in one joint batch), wider critics; published
# at update-to-data 1 where REDQ / DroQ use 20.
# One entry per base env (anchored), then one per catalogue task that zoo_configs/sac.yml has an RL entry for.
# Decisions (issue 31):
# - CrossQ's published defaults, which are sb3-contrib's and RL Zoo's crossq.yml (its BipedalWalker entry):
#   lr 1e-3, UTD 1 (train_freq 1, gradient_steps 1), the actor updated every 3rd critic step (policy_delay 3),
#   actor [256, 256] and critics [1024, 1024] (RL Zoo's MuJoCo entries use 2048), Adam betas (0.5, 0.999) and
#   batch renorm momentum 0.01 with 100k warm-up steps (the policy's defaults, not repeated here).
#   No tau / target_update_interval: CrossQ has no target network (the keys are refused).
# - The rest as SAC's entry (buffer 300k, batch 256, gamma 0.99, 1000 random steps) so rows compare.
# - No set-policy, DAgger or fine-tuning entries: SetPolicy and ResidualPolicy are built for SAC / TD3 / DDPG
#   only, and DAgger regresses the actor in training mode, which batch renorm does not allow for
#   (tasks/catalogue/configs.py refuses `demonstrations` for crossq); a task without an entry here falls back to its
#   base env's (an MLP from scratch).
MagMan/Position-v0: &crossq-position
  n_timesteps: !!float 1e5
  policy: "MlpPolicy"
  learning_rate: !!float 1e-3
  buffer_size: 300000
  batch_size: 256
  learning_starts: 1000
  gamma: 0.99
  train_freq: 1
  gradient_steps: 1
  policy_delay: 3
  policy_kwargs: "dict(net_arch=dict(pi=[256, 256], qf=[1024, 1024]))"

MagMan/CoilForce-v0: &crossq-coil
  <<: *crossq-position

MagMan/Shaping-v0: &crossq-shaping
  <<: *crossq-position

MagMan/Mixing-v0: &crossq-mixing
  <<: *crossq-position

MagMan/Brownian-v0: &crossq-brownian
  <<: *crossq-position

# The catalogue's tasks: the same overrides as zoo_configs/sac.yml (see its comments for why).
# Decision (issue 31): position's critics are 2x256, as coil-arena's below and for the same reason: at 2x1024 the
# learning row's 100k steps take 3-4 h a run on one core here (over the hour a run has); with 2x256 CrossQ met the
# stopping check on 3 of 3 seeds in 14.7 min (benchmarks/results/to_target.md, arm crossq-qf256). The other position
# tasks keep the published width.
MagManTask/position-v0:
  <<: *crossq-position
  normalize: "dict(norm_obs=True, norm_reward=False)"
  policy_kwargs: "dict(net_arch=dict(pi=[256, 256], qf=[256, 256]))"
MagManTask/position-precise-v0:
  <<: *crossq-position
  normalize: "dict(norm_obs=True, norm_reward=False)"
MagManTask/position-delay-v0:
  <<: *crossq-position
  normalize: "dict(norm_obs=True, norm_reward=False)"
  n_timesteps: !!float 1.5e5
MagManTask/position-novel-v0:
  <<: *crossq-position
  normalize: "dict(norm_obs=True, norm_reward=False)"
  n_timesteps: !!float 1.5e5
MagManTask/position-real-v0:
  <<: *crossq-position
  normalize: "dict(norm_obs=True, norm_reward=False)"
  n_timesteps: !!float 1.5e5
MagManTask/position-2-v0:
  <<: *crossq-position
MagManTask/position-5-v0:
  <<: *crossq-position
  normalize: "dict(norm_obs=True, norm_reward=False)"
  learning_starts: 2000
  n_timesteps: !!float 3e5
MagManTask/coil-v0:
  <<: *crossq-coil
# A contextual bandit: gamma 0, as SAC's entry.
# Decision (issue 31): coil-arena's critics are 2x256, not the published 2x1024: at 2x1024 one update costs
# 100-160 ms on one core here (benchmarks/results/policy_cost.md), so the row's 100k steps would take 3-4.5 h, over
# the hour a run has; 2x256 is SAC's and TQC's width on this task.
MagManTask/coil-arena-v0:
  <<: *crossq-coil
  gamma: 0.0
  normalize: "dict(norm_obs=True, norm_reward=False)"
  policy_kwargs: "dict(net_arch=dict(pi=[256, 256], qf=[256, 256]))"
MagManTask/coil-arena-full-v0:
  <<: *crossq-coil
  gamma: 0.0
  normalize: "dict(norm_obs=True, norm_reward=False)"
MagManTask/shaping-v0:
  <<: *crossq-shaping
  n_timesteps: !!float 3e5
MagManTask/shaping-nodyn-v0:
  <<: *crossq-shaping
  n_timesteps: !!float 3e5
MagManTask/shaping-20-nodyn-v0:
  <<: *crossq-shaping
  learning_starts: 2000
  n_timesteps: !!float 3e5
MagManTask/shaping-variable-v0:
  <<: *crossq-shaping
  learning_starts: 2000
MagManTask/mixing-v0:
  <<: *crossq-mixing
MagManTask/mixing-nodyn-v0:
  <<: *crossq-mixing
  n_timesteps: !!float 3e5
MagManTask/mixing-20-nodyn-v0:
  <<: *crossq-mixing
  learning_starts: 2000
MagManTask/brownian-v0:
  <<: *crossq-brownian
MagManTask/brownian-coverage-v0:
  <<: *crossq-brownian
  normalize: "dict(norm_obs=True, norm_reward=False)"
  gamma: 0.95
MagManTask/shaping-hier-v0:
  <<: *crossq-shaping
  n_timesteps: !!float 5e4
MagManTask/shaping-hier-mean-v0:   # the reward the held steps' mean (the finetune recipe's task)
  <<: *crossq-shaping
  n_timesteps: !!float 5e4
MagManTask/shaping-20-hier-v0:
  <<: *crossq-shaping
  n_timesteps: !!float 5e4
MagManTask/shaping-hier-real-v0:
  <<: *crossq-shaping
  n_timesteps: !!float 5e4
MagManTask/mixing-hier-v0:
  <<: *crossq-mixing
  n_timesteps: !!float 5e4

# The variable-count tasks (VariableObjects; their set-policy and DAgger recipes are in zoo_configs/recipes/): the
# base env's settings with the flat MLP, which sees absent slots as zeros.
MagManTask/position-1to5-v0:
  <<: *crossq-position
MagManTask/shaping-5to20-nodyn-v0:
  <<: *crossq-shaping
MagManTask/shaping-5to15-nodyn-v0:
  <<: *crossq-shaping
MagManTask/mixing-4to20-nodyn-v0:
  <<: *crossq-mixing
