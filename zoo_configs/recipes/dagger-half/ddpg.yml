# Recipe "dagger-half" (tasks/catalogue/recipes.py), RL Baselines3 Zoo format keyed by the task's id: `make train TASK=<task> RECIPE=dagger-half ALGO=ddpg`.
# Each entry was the catalogue's method-task named below (tasks/catalogue/legacy.py) until issue 28 split tasks from recipes;
# its hyperparameters are unchanged (the anchors of zoo_configs/ddpg.yml resolved).

# One DAgger policy over a range of counts (issue 12). With 20 slots a sample holds up to 4 x the 10-ball
# pairs, so the regression batch is 128 (the Adam steps then cost about what the 10-ball runs' do).
# (was shaping-nodyn-dagger-half)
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
  policy_kwargs: dict(net_arch=[64, 64], pooling='relation')
  demonstrations: dict(expert='planner', iterations=6, episodes=20, grad_steps=3000)
