# Recipe "dagger-pairs" (tasks/catalogue/recipes.py), RL Baselines3 Zoo format keyed by the task's id: `make train TASK=<task> RECIPE=dagger-pairs ALGO=ddpg`.
# Each entry was the catalogue's method-task named below (tasks/catalogue/legacy.py) until issue 28 split tasks from recipes;
# its hyperparameters are unchanged (the anchors of zoo_configs/ddpg.yml resolved).

# The same planners taught again through the hierarchy (coils mode with dynamics, planner -> PID -> allocator):
# DAgger from the shipped no-dynamics agent, 6 iterations of 20 episodes (12,000 labelled decisions).
# The relation pool's one-layer messages imitate the mixing planner with a loss of 0.027 (shaping: 0.0024);
# two-layer messages that read both balls (pooling='pairs') fitted it to 0.009 in a pilot (its episodes from
# seed 10 000, judged on seeds 2000-2009, never the held-out 1000-1019).
# (was mixing-nodyn-dagger-pairs)
MagManTask/mixing-nodyn-v0:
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
  policy_kwargs: dict(net_arch=[64, 64], pooling='pairs')
  demonstrations: dict(expert='planner', iterations=12, episodes=20, grad_steps=3000)


# (was mixing-4to20-nodyn-dagger)
MagManTask/mixing-4to20-nodyn-v0:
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
  policy_kwargs: dict(net_arch=[64, 64], pooling='pairs')
  demonstrations: dict(expert='planner', iterations=12, episodes=20, grad_steps=3000, batch_size=128)
