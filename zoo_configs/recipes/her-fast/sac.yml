# Recipe "her-fast" (issue 31; tasks/catalogue/recipes.py): the "her" recipe (zoo_configs/recipes/her/sac.yml: the
# position task as a goal env, HerReplayBuffer, 4 'future' goals) with the settings that solved position within
# 3 minutes on every declared seed in benchmarks/results/to_target.md (arm her-sac-w64-slim-fused-margin), and
# training stopped at its target:
# - policy_kwargs: 2x64 networks and torch's fused Adam (one kernel per optimiser step).
# - replay_buffer_class: tasks.policies.her_buffer.SlimHerReplayBuffer (the same relabelling, keeping only the
#   info the reward reads).
# - callback StopAtTarget (tasks/training/callbacks.py): every 1,250 env steps 20 evaluation episodes (the run's
#   callback seeds, never the held-out ones); training stops at the first evaluation with 100 % success and a
#   median final distance of at most 1.5 mm, a margin under the task's target (95 %, 2 mm): the stopping rule
#   to_target.md's arm was piloted with (seeds 2003-2005). The model at the stop is the run's final model.
# - n_timesteps 30,000: the cap where no evaluation meets it.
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
  policy_kwargs: "dict(net_arch=[64, 64], optimizer_kwargs=dict(fused=True))"
  normalize: "dict(norm_obs=True, norm_reward=False)"
  replay_buffer_class: tasks.policies.her_buffer.SlimHerReplayBuffer
  replay_buffer_kwargs: "dict(n_sampled_goal=4, goal_selection_strategy='future', copy_info_dict=True)"
  env_wrapper:
    - magman_env.goal.GoalPosition
  callback:
    - tasks.training.callbacks.StopAtTarget: {success: 1.0, median_error: 0.0015, eval_freq: 1250, eval_episodes: 20}
