# Recipe "her-fast" for TQC (sb3-contrib; issue 31: TQC against SAC on position's fastest recipe): sac.yml beside
# it with TQC's distributional critic, nothing else changed, so a TQC row differs from the SAC row only by the
# critic. What each key does: sac.yml's header. The critic: zoo_configs/tqc.yml's (2 critics of 25 quantiles, the
# top 2 per critic dropped), TQC's published defaults. TQC's policy takes the same optimizer_kwargs (fused Adam).
# Not piloted or tuned: the declared seeds 0-2 run as they are (nothing here was chosen on them).
# CrossQ has no entry: sb3-contrib's CrossQ has only an MlpPolicy, and HER's goal observations are dictionaries
# (MultiInputPolicy).
MagManTask/position-v0:
  n_timesteps: !!float 3e4
  policy: "MultiInputPolicy"
  learning_rate: !!float 3e-4
  buffer_size: 300000
  batch_size: 256
  learning_starts: 1000
  gamma: 0.99
  tau: 0.005
  train_freq: 1
  gradient_steps: 1
  top_quantiles_to_drop_per_net: 2
  policy_kwargs: "dict(net_arch=[64, 64], n_critics=2, n_quantiles=25, optimizer_kwargs=dict(fused=True))"
  normalize: "dict(norm_obs=True, norm_reward=False)"
  replay_buffer_class: tasks.policies.her_buffer.SlimHerReplayBuffer
  replay_buffer_kwargs: "dict(n_sampled_goal=4, goal_selection_strategy='future', copy_info_dict=True)"
  env_wrapper:
    - magman_env.goal.GoalPosition
  callback:
    - tasks.training.callbacks.StopAtTarget: {success: 1.0, median_error: 0.0015, eval_freq: 1250, eval_episodes: 20,
                                          gate: 0.5}
