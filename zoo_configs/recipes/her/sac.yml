# Recipe "her" (issue 28; tasks/catalogue/recipes.py): the position task as a goal-conditioned env with hindsight
# experience replay. RL Baselines3 Zoo format, keyed by the task's id; `make train TASK=position RECIPE=her` and
# `python -m rl_zoo3.train --algo sac --env MagManTask/position-v0 --conf-file zoo_configs/recipes/her/sac.yml
#  --gym-packages tasks.catalogue.tasks tasks.policies.residual_policy tasks.policies.set_policy` read the same entry (the two policy
#  modules add ResidualPolicy and SetPolicy to SB3's policy names; the catalogue alone registers the tasks).
# - env_wrapper: magman_env.goal.GoalPosition turns the observation into {observation (without the goal),
#   achieved_goal (true ball positions, m), desired_goal (goals, m)}; its compute_reward is the env's reward
#   for any goal (so a relabelled transition's reward is what the env would have paid).
# - policy MultiInputPolicy (one MLP over the dict's entries, concatenated).
# - HerReplayBuffer, 4 relabelled goals per real one from later in the same episode ('future');
#   copy_info_dict=True: the reward's speed test (a ball is done slower than 0.01 m/s) and action term come
#   from each transition's info, which the buffer keeps only with it.
# - Every other key is the task's scratch entry (zoo_configs/sac.yml): budget, learning rate, networks, and
#   normalize (VecNormalize normalises every key of the dict; the buffer keeps raw goals, so relabelling and
#   compute_reward see metres).
# Not here: position-delay and position-real (GoalPosition refuses a delayed or noisy observation: the achieved
# goal, the true position, would show the policy what they hide).
MagManTask/position-v0: &sac-her
  n_timesteps: !!float 1e5
  policy: "MultiInputPolicy"
  learning_rate: !!float 3e-4
  buffer_size: 300000
  batch_size: 256
  learning_starts: 1000
  gamma: 0.99
  tau: 0.005
  train_freq: 1
  gradient_steps: 1
  policy_kwargs: "dict(net_arch=[256, 256])"
  normalize: "dict(norm_obs=True, norm_reward=False)"
  replay_buffer_class: HerReplayBuffer
  replay_buffer_kwargs: "dict(n_sampled_goal=4, goal_selection_strategy='future', copy_info_dict=True)"
  env_wrapper:
    - magman_env.goal.GoalPosition
MagManTask/position-precise-v0:
  <<: *sac-her
MagManTask/position-novel-v0:
  <<: *sac-her
  n_timesteps: !!float 1.5e5
MagManTask/position-2-v0:
  <<: *sac-her
  normalize: false
MagManTask/position-5-v0:
  <<: *sac-her
  learning_starts: 2000
  n_timesteps: !!float 3e5
