# Recipe "set-relation" (tasks/catalogue/recipes.py), RL Baselines3 Zoo format keyed by the task's id: `make train TASK=<task> RECIPE=set-relation ALGO=sac`.
# Each entry was the catalogue's method-task named below (tasks/catalogue/legacy.py) until issue 28 split tasks from recipes;
# its hyperparameters are unchanged (the anchors of zoo_configs/sac.yml resolved).

# The relation pool (issue 12): each ball also pools messages from the others' relative positions.
# (was shaping-nodyn-set-relation)
MagManTask/shaping-nodyn-v0:
  n_timesteps: 50000
  policy: SetPolicy
  learning_rate: 0.0003
  buffer_size: 300000
  batch_size: 256
  learning_starts: 1000
  gamma: 0.99
  tau: 0.005
  train_freq: 1
  gradient_steps: 1
  policy_kwargs: dict(net_arch=[64, 64], pooling='relation')
