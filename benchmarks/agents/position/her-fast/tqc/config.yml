MagManTask/position-v0:
  batch_size: 256
  buffer_size: 300000
  callback:
  - tasks.training.callbacks.StopAtTarget:
      eval_episodes: 20
      eval_freq: 1250
      gate: 0.5
      median_error: 0.0015
      success: 1.0
  env_wrapper:
  - magman_env.goal.GoalPosition
  gamma: 0.99
  gradient_steps: 1
  learning_rate: 0.0003
  learning_starts: 1000
  n_timesteps: 30000.0
  normalize: dict(norm_obs=True, norm_reward=False)
  policy: MultiInputPolicy
  policy_kwargs:
    n_critics: 2
    n_quantiles: 25
    net_arch:
    - 64
    - 64
    optimizer_kwargs:
      fused: true
  replay_buffer_class: tasks.policies.her_buffer.SlimHerReplayBuffer
  replay_buffer_kwargs: dict(n_sampled_goal=4, goal_selection_strategy='future', copy_info_dict=True)
  tau: 0.005
  top_quantiles_to_drop_per_net: 2
  train_freq: 1
