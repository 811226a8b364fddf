# RL Baselines3 Zoo format (keyed by env id); used by `make train` and by rl_zoo3.train.
# One entry per base env (anchored), then one per catalogue task (MagManTask/<task>-v0, see
# tasks/catalogue/tasks.py): `make train TASK=<task>` reads the task's entry (falling back to its base env's),
# and `python -m rl_zoo3.train --env MagManTask/<task>-v0 --gym-packages tasks.catalogue.tasks` reads the same.
# A task overrides what differs after the `<<:` merge.
MagMan/Position-v0: &ddpg-position
  n_timesteps: !!float 1e5
  policy: "MlpPolicy"
  learning_rate: !!float 1e-3
  buffer_size: 300000
  batch_size: 256
  learning_starts: 1000
  gamma: 0.99
  tau: 0.005
  train_freq: 1
  gradient_steps: 1
  noise_type: "normal"
  noise_std: 0.1
  policy_kwargs: "dict(net_arch=[400, 300])"

MagMan/CoilForce-v0: &ddpg-coil
  n_timesteps: !!float 1e5
  policy: "MlpPolicy"
  learning_rate: !!float 1e-3
  buffer_size: 300000
  batch_size: 256
  learning_starts: 1000
  gamma: 0.99
  tau: 0.005
  train_freq: 1
  gradient_steps: 1
  noise_type: "normal"
  noise_std: 0.1
  policy_kwargs: "dict(net_arch=[400, 300])"

MagMan/Shaping-v0: &ddpg-shaping
  n_timesteps: !!float 1e5
  policy: "MlpPolicy"
  learning_rate: !!float 1e-3
  buffer_size: 300000
  batch_size: 256
  learning_starts: 1000
  gamma: 0.99
  tau: 0.005
  train_freq: 1
  gradient_steps: 1
  noise_type: "normal"
  noise_std: 0.1
  policy_kwargs: "dict(net_arch=[400, 300])"

MagMan/Mixing-v0: &ddpg-mixing
  n_timesteps: !!float 1e5
  policy: "MlpPolicy"
  learning_rate: !!float 1e-3
  buffer_size: 300000
  batch_size: 256
  learning_starts: 1000
  gamma: 0.99
  tau: 0.005
  train_freq: 1
  gradient_steps: 1
  noise_type: "normal"
  noise_std: 0.1
  policy_kwargs: "dict(net_arch=[400, 300])"

MagMan/Brownian-v0: &ddpg-brownian
  n_timesteps: !!float 1e5
  policy: "MlpPolicy"
  learning_rate: !!float 1e-3
  buffer_size: 300000
  batch_size: 256
  learning_starts: 1000
  gamma: 0.99
  tau: 0.005
  train_freq: 1
  gradient_steps: 1
  noise_type: "normal"
  noise_std: 0.1
  policy_kwargs: "dict(net_arch=[400, 300])"

# The catalogue's tasks.
# Decision (issue 14): the position tasks normalise their
# observations. Positions are metres in 0-0.2 and goals too, so the 5 mm the success needs is 0.005 of an input:
# the unnormalised seed-0 agent (85 % held out) stopped at rest 6-10 mm from its goal, action ~0, in every failure.
MagManTask/position-v0:
  <<: *ddpg-position
  normalize: "dict(norm_obs=True, norm_reward=False)"
MagManTask/position-precise-v0:
  <<: *ddpg-position
  normalize: "dict(norm_obs=True, norm_reward=False)"
MagManTask/position-delay-v0:
  <<: *ddpg-position
  normalize: "dict(norm_obs=True, norm_reward=False)"
  n_timesteps: !!float 1.5e5
MagManTask/position-novel-v0:
  <<: *ddpg-position
  normalize: "dict(norm_obs=True, norm_reward=False)"
  n_timesteps: !!float 1.5e5
# The real platform's sensing: no velocities, 40 ms delay, 0.7 mm camera noise (issue 14).
MagManTask/position-real-v0:
  <<: *ddpg-position
  normalize: "dict(norm_obs=True, norm_reward=False)"
  n_timesteps: !!float 1.5e5
MagManTask/position-2-v0:
  <<: *ddpg-position
MagManTask/position-5-v0:
  <<: *ddpg-position
  normalize: "dict(norm_obs=True, norm_reward=False)"
  learning_starts: 2000
  n_timesteps: !!float 3e5
MagManTask/coil-v0:
  <<: *ddpg-coil
# Every step is a fresh question (position, desired force) independent of the action: a contextual bandit,
# so gamma 0 (the critic learns the reward itself); observations normalised (metres and newtons are tiny).
MagManTask/coil-arena-v0:
  <<: *ddpg-coil
  gamma: 0.0
  normalize: "dict(norm_obs=True, norm_reward=False)"
# The all-64-coil variant (SAC: 0 % in its evaluations over 57k steps).
MagManTask/coil-arena-full-v0:
  <<: *ddpg-coil
  gamma: 0.0
  normalize: "dict(norm_obs=True, norm_reward=False)"
MagManTask/shaping-v0:
  <<: *ddpg-shaping
MagManTask/shaping-nodyn-v0:
  <<: *ddpg-shaping
  n_timesteps: !!float 3e5
MagManTask/shaping-20-nodyn-v0:
  <<: *ddpg-shaping
  learning_starts: 2000
  n_timesteps: !!float 3e5
MagManTask/shaping-variable-v0:
  <<: *ddpg-shaping
  learning_starts: 2000
MagManTask/mixing-v0:
  <<: *ddpg-mixing
MagManTask/mixing-nodyn-v0:
  <<: *ddpg-mixing
  n_timesteps: !!float 3e5
MagManTask/mixing-20-nodyn-v0:
  <<: *ddpg-mixing
  learning_starts: 2000
MagManTask/brownian-v0:
  <<: *ddpg-brownian
# The coverage so far in the observation (issue 13); observations normalised as in the position tasks.
MagManTask/brownian-coverage-v0:
  <<: *ddpg-brownian
  normalize: "dict(norm_obs=True, norm_reward=False)"
  # Its reward's episode sum is the final metric and SMC, the greedy descent on it, reaches 100 %: a short
  # horizon (0.95: ~20 steps, 0.4 s, the ball's response to a force) is enough.
  gamma: 0.95

# --- Planner hierarchy (issue 13): one env step is one decision (10 control steps through PID + allocator),
# 100 decisions per episode; the observation is the no-dynamics task's, so these also fine-tune its agents.
MagManTask/shaping-hier-v0:
  <<: *ddpg-shaping
  n_timesteps: !!float 5e4
MagManTask/shaping-hier-mean-v0:   # the reward the held steps' mean (the finetune recipe's task)
  <<: *ddpg-shaping
  n_timesteps: !!float 5e4
MagManTask/shaping-20-hier-v0:
  <<: *ddpg-shaping
  n_timesteps: !!float 5e4
MagManTask/shaping-hier-real-v0:
  <<: *ddpg-shaping
  n_timesteps: !!float 5e4
MagManTask/mixing-hier-v0:
  <<: *ddpg-mixing
  n_timesteps: !!float 5e4



# The variable-count tasks (VariableObjects; their set-policy and DAgger recipes are in zoo_configs/recipes/): the
# base env's settings with the flat MLP, which sees absent slots as zeros.
MagManTask/position-1to5-v0:
  <<: *ddpg-position
MagManTask/shaping-5to20-nodyn-v0:
  <<: *ddpg-shaping
MagManTask/shaping-5to15-nodyn-v0:
  <<: *ddpg-shaping
MagManTask/mixing-4to20-nodyn-v0:
  <<: *ddpg-mixing
