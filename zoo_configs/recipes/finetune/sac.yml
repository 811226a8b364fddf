# Recipe "finetune" (tasks/catalogue/recipes.py), RL Baselines3 Zoo format keyed by the task's id: `make train TASK=<task> RECIPE=finetune ALGO=sac`.
# Each entry was the catalogue's method-task named below (tasks/catalogue/legacy.py) until issue 28 split tasks from recipes;
# its hyperparameters are unchanged (the anchors of zoo_configs/sac.yml resolved).

# Fine-tuning (issue 13): the shipped no-dynamics agent's networks continue on the hierarchy (the zoo's
# --trained-agent; `make train TASK=shaping-hier-mean RECIPE=finetune`). rl_zoo3 cannot train this entry: it passes the
# project's keys (trained_agent, actor_warmup) to SB3, which refuses them; train it with make train.
# (was shaping-hier-ft)
MagManTask/shaping-hier-mean-v0:
  n_timesteps: 10000
  policy: MlpPolicy
  learning_rate: 0.0003
  buffer_size: 300000
  batch_size: 256
  learning_starts: 200
  gamma: 0.99
  tau: 0.005
  train_freq: 1
  gradient_steps: 1
  policy_kwargs: dict(net_arch=[256, 256])
  trained_agent: benchmarks/agents/shaping-nodyn/scratch/sac
  # Critic warm-up: the trained actor is held for the first 2000 decisions while the critics learn its value
  # on the dynamics (without it the score fell from the unchanged transfer's 0.721 to 0.648 in 10k decisions).
  actor_warmup: 2000
