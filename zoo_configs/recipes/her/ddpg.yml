# Recipe "her" for DDPG (see sac.yml beside it for what each key does): the position tasks as goal envs
# (magman_env.goal.GoalPosition) with HerReplayBuffer; every other key is the task's scratch entry
# (zoo_configs/ddpg.yml). Not here: position-delay and position-real (GoalPosition refuses them).
MagManTask/position-v0: &ddpg-her
  n_timesteps: !!float 1e5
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
  policy_kwargs: "dict(net_arch=[400, 300])"
  normalize: "dict(norm_obs=True, norm_reward=False)"
  replay_buffer_class: HerReplayBuffer
  replay_buffer_kwargs: "dict(n_sampled_goal=4, goal_selection_strategy='future', copy_info_dict=True)"
  env_wrapper:
    - magman_env.goal.GoalPosition
MagManTask/position-precise-v0:
  <<: *ddpg-her
MagManTask/position-novel-v0:
  <<: *ddpg-her
  n_timesteps: !!float 1.5e5
MagManTask/position-2-v0:
  <<: *ddpg-her
  normalize: false
MagManTask/position-5-v0:
  <<: *ddpg-her
  learning_starts: 2000
  n_timesteps: !!float 3e5
