# Recipe "dagger-meanmax" (tasks/catalogue/recipes.py), RL Baselines3 Zoo format keyed by the task's id: `make train TASK=<task> RECIPE=dagger-meanmax ALGO=ddpg`.
# Each entry was the catalogue's method-task named below (tasks/catalogue/legacy.py) until issue 28 split tasks from recipes;
# its hyperparameters are unchanged (the anchors of zoo_configs/ddpg.yml resolved).

# (was shaping-nodyn-dagger-meanmax)
MagManTask/shaping-nodyn-v0:
  n_timesteps: 1000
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
  demonstrations: dict(expert='planner', iterations=12, episodes=20, grad_steps=3000)

# Position, one policy for 1-5 balls (issue 12), taught by the PID: balls do not interact, so mean/max pooling.
# (was position-1to5-dagger)
MagManTask/position-1to5-v0:
  n_timesteps: 1000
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
  demonstrations: dict(expert='pid', iterations=10, episodes=20, grad_steps=3000)
