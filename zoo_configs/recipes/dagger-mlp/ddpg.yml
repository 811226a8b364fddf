# Recipe "dagger-mlp" (tasks/catalogue/recipes.py), RL Baselines3 Zoo format keyed by the task's id: `make train TASK=<task> RECIPE=dagger-mlp ALGO=ddpg`.
# Each entry was the catalogue's method-task named below (tasks/catalogue/legacy.py) until issue 28 split tasks from recipes;
# its hyperparameters are unchanged (the anchors of zoo_configs/ddpg.yml resolved).

# The architectures compared under the same teacher and budget (issue 12): the flat MLP and mean/max pooling.
# (was shaping-nodyn-dagger-mlp)
MagManTask/shaping-nodyn-v0:
  n_timesteps: 1000
  policy: MlpPolicy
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
  policy_kwargs: dict(net_arch=[400, 300])
  demonstrations: dict(expert='planner', iterations=12, episodes=20, grad_steps=3000)
