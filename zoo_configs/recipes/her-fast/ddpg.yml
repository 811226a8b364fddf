# Recipe "her-fast" for DDPG (issue 31: the four algorithms on position's fastest recipe): recipe "her"'s DDPG
# entry (zoo_configs/recipes/her/ddpg.yml: lr 1e-3, Gaussian action noise 0.1, the task's scratch keys) with what
# her-fast changes in SAC's (sac.yml beside it, whose header says what each key does): 2x64 networks and fused
# Adam, the slim HER buffer, n_timesteps 30,000 and the stop at the first periodic evaluation meeting the target.
# Not piloted or tuned: the declared seeds 0-2 run as they are (nothing here was chosen on them).
MagManTask/position-v0:
  n_timesteps: !!float 3e4
  policy: "MultiInputPolicy"
  learning_rate: !!float 1e-3
  buffer_size: 300000
  batch_size: 256
  learning_starts: 1000
  gamma: 0.99
  tau: 0.005
  train_freq: 1
  gradient_steps: 1
  noise_type: "normal"
  noise_std: 0.1
  policy_kwargs: "dict(net_arch=[64, 64], optimizer_kwargs=dict(fused=True))"
  normalize: "dict(norm_obs=True, norm_reward=False)"
  replay_buffer_class: tasks.policies.her_buffer.SlimHerReplayBuffer
  replay_buffer_kwargs: "dict(n_sampled_goal=4, goal_selection_strategy='future', copy_info_dict=True)"
  env_wrapper:
    - magman_env.goal.GoalPosition
  callback:
    - tasks.training.callbacks.StopAtTarget: {success: 1.0, median_error: 0.0015, eval_freq: 1250, eval_episodes: 20,
                                          gate: 0.5}
