# Recipe "dagger-pairs" (tasks/catalogue/recipes.py), RL Baselines3 Zoo format keyed by the task's id: `make train TASK=<task> RECIPE=dagger-pairs ALGO=sac`.
# Each entry was the catalogue's method-task named below (tasks/catalogue/legacy.py) until issue 28 split tasks from recipes;
# its hyperparameters are unchanged (the anchors of zoo_configs/sac.yml resolved).

# The same planners taught again through the hierarchy (coils mode with dynamics, planner -> PID -> allocator):
# DAgger from the shipped no-dynamics agent, 6 iterations of 20 episodes (12,000 labelled decisions).
# The relation pool's one-layer messages imitate the mixing planner with a loss of 0.027 (shaping: 0.0024);
# two-layer messages that read both balls (pooling='pairs') fitted it to 0.009 in a pilot (its episodes from
# seed 10 000, judged on seeds 2000-2009, never the held-out 1000-1019).
# (was mixing-nodyn-dagger-pairs)
MagManTask/mixing-nodyn-v0:
  n_timesteps: 1000
  policy: SetPolicy
  learning_rate: 0.0003
  buffer_size: 300000
  batch_size: 256
  learning_starts: 1000
  gamma: 0.99
  tau: 0.005
  train_freq: 1
  gradient_steps: 1
  policy_kwargs: dict(net_arch=[64, 64], pooling='pairs')
  demonstrations: dict(expert='planner', iterations=12, episodes=20, grad_steps=3000)

# The same recipe from the pair-message planner (issue 12's architecture for mixing, chosen on pilot seeds).
# (was mixing-hier-dagger-pairs)
MagManTask/mixing-hier-v0:
  n_timesteps: 100
  policy: SetPolicy
  learning_rate: 0.0003
  buffer_size: 300000
  batch_size: 256
  learning_starts: 1000
  gamma: 0.99
  tau: 0.005
  train_freq: 1
  gradient_steps: 1
  policy_kwargs: dict(net_arch=[64, 64], pooling='pairs')
  trained_agent: benchmarks/agents/mixing-nodyn/dagger-pairs/sac
  demonstrations: dict(expert='planner', iterations=6, episodes=20, grad_steps=2000)

# (was mixing-4to20-nodyn-dagger)
MagManTask/mixing-4to20-nodyn-v0:
  n_timesteps: 1000
  policy: SetPolicy
  learning_rate: 0.0003
  buffer_size: 300000
  batch_size: 256
  learning_starts: 1000
  gamma: 0.99
  tau: 0.005
  train_freq: 1
  gradient_steps: 1
  policy_kwargs: dict(net_arch=[64, 64], pooling='pairs')
  demonstrations: dict(expert='planner', iterations=12, episodes=20, grad_steps=3000, batch_size=128)
