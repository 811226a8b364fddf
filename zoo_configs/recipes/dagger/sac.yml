# Recipe "dagger" (tasks/catalogue/recipes.py), RL Baselines3 Zoo format keyed by the task's id: `make train TASK=<task> RECIPE=dagger ALGO=sac`.
# Each entry was the catalogue's method-task named below (tasks/catalogue/legacy.py) until issue 28 split tasks from recipes;
# its hyperparameters are unchanged (the anchors of zoo_configs/sac.yml resolved).

# --- Learned from the gradient planner (tasks/policies/demonstrations.py): the relation set policy's actor trained by
# DAgger on the planner, 12 iterations of 20 episodes (48,000 labelled env steps), then no RL update
# (n_timesteps <= learning_starts): the model saved is the imitation policy, in the algorithm's format.
# rl_zoo3 does not read `demonstrations` (a project key, like actor_warmup): train these with `make train`.
# (was shaping-nodyn-dagger)
MagManTask/shaping-nodyn-v0:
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
  policy_kwargs: dict(net_arch=[64, 64], pooling='relation')
  demonstrations: dict(expert='planner', iterations=12, episodes=20, grad_steps=3000)

# (was mixing-nodyn-dagger)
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
  policy_kwargs: dict(net_arch=[64, 64], pooling='relation')
  demonstrations: dict(expert='planner', iterations=12, episodes=20, grad_steps=3000)

# (was shaping-hier-dagger)
MagManTask/shaping-hier-v0:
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
  policy_kwargs: dict(net_arch=[64, 64], pooling='relation')
  trained_agent: benchmarks/agents/shaping-nodyn/dagger/sac
  demonstrations: dict(expert='planner', iterations=6, episodes=20, grad_steps=2000)

# (was mixing-hier-dagger)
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
  policy_kwargs: dict(net_arch=[64, 64], pooling='relation')
  trained_agent: benchmarks/agents/mixing-nodyn/dagger/sac
  demonstrations: dict(expert='planner', iterations=6, episodes=20, grad_steps=2000)

# (was shaping-5to20-nodyn-dagger)
MagManTask/shaping-5to20-nodyn-v0:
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
  policy_kwargs: dict(net_arch=[64, 64], pooling='relation')
  demonstrations: dict(expert='planner', iterations=12, episodes=20, grad_steps=3000, batch_size=128)

# (was shaping-5to15-nodyn-dagger)
MagManTask/shaping-5to15-nodyn-v0:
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
  policy_kwargs: dict(net_arch=[64, 64], pooling='relation')
  demonstrations: dict(expert='planner', iterations=12, episodes=20, grad_steps=3000, batch_size=128)
