# Recipe "set" (tasks/catalogue/recipes.py), RL Baselines3 Zoo format keyed by the task's id: `make train TASK=<task> RECIPE=set ALGO=ddpg`.
# Each entry was the catalogue's method-task named below (tasks/catalogue/legacy.py) until issue 28 split tasks from recipes;
# its hyperparameters are unchanged (the anchors of zoo_configs/ddpg.yml resolved).

# --- Object-set policies (issue 12; tasks/policies/set_policy.py): one permutation-equivariant actor and critic for any
# number of objects, trained over a range of counts (VariableObjects) and scored per count with
# `python -m tasks.cli evaluate --agent RUN --n-objects 5,10,15,20`. The ids below are the variable-count tasks
# the issue's targets need; they train once tasks/catalogue/tasks.py defines them (see README "Object-set policies").
# On an existing task: `python -m tasks.cli train --task shaping-nodyn --recipe scratch --hyperparams policy=SetPolicy`.
# net_arch: the per-object widths (encoder, head and critic alike); normalize and frame_stack are refused.
# (was position-1to5-set)
MagManTask/position-1to5-v0:
  n_timesteps: 300000
  policy: SetPolicy
  learning_rate: 0.001
  buffer_size: 300000
  batch_size: 256
  learning_starts: 2000
  gamma: 0.99
  tau: 0.005
  train_freq: 1
  gradient_steps: 1
  noise_type: normal
  noise_std: 0.1
  policy_kwargs: dict(net_arch=[64, 64])

# 10 balls as shaping-nodyn, the set policy against the flat MLP: 50k steps, half the MLP's 100k, which is what
# issue 12's sample-efficiency target asks (the MLP's final score in at most half its steps).
# (was shaping-nodyn-set)
MagManTask/shaping-nodyn-v0:
  n_timesteps: 50000
  policy: SetPolicy
  learning_rate: 0.001
  buffer_size: 300000
  batch_size: 256
  learning_starts: 1000
  gamma: 0.99
  tau: 0.005
  train_freq: 1
  gradient_steps: 1
  noise_type: normal
  noise_std: 0.1
  policy_kwargs: dict(net_arch=[64, 64])

# (was shaping-5to20-nodyn-set)
MagManTask/shaping-5to20-nodyn-v0:
  n_timesteps: 300000
  policy: SetPolicy
  learning_rate: 0.001
  buffer_size: 300000
  batch_size: 256
  learning_starts: 2000
  gamma: 0.99
  tau: 0.005
  train_freq: 1
  gradient_steps: 1
  noise_type: normal
  noise_std: 0.1
  policy_kwargs: dict(net_arch=[64, 64])

# (was shaping-5to15-nodyn-set)
MagManTask/shaping-5to15-nodyn-v0:
  n_timesteps: 300000
  policy: SetPolicy
  learning_rate: 0.001
  buffer_size: 300000
  batch_size: 256
  learning_starts: 2000
  gamma: 0.99
  tau: 0.005
  train_freq: 1
  gradient_steps: 1
  noise_type: normal
  noise_std: 0.1
  policy_kwargs: dict(net_arch=[64, 64])

# (was mixing-4to20-nodyn-set)
MagManTask/mixing-4to20-nodyn-v0:
  n_timesteps: 300000
  policy: SetPolicy
  learning_rate: 0.001
  buffer_size: 300000
  batch_size: 256
  learning_starts: 2000
  gamma: 0.99
  tau: 0.005
  train_freq: 1
  gradient_steps: 1
  noise_type: normal
  noise_std: 0.1
  policy_kwargs: dict(net_arch=[64, 64])
