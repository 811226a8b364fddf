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
#   gate 0.5: an evaluation falls only where at least half of the last 20 training episodes succeeded. The
#   evaluations of a failing policy run 500-step episodes at 1-2 ms a step (SB3's predict): the first runs spent
#   over half their wall time in them. On pilot seed 2000 the training episodes first reached 0.5 at 11,250
#   steps and its stop fell at 13,750 (training 0.9); the declared seeds' first runs, seen too, stopped where
#   training success was 0.95-1.0. The gated reruns of the declared seeds did not repeat the first runs step
#   for step (seed 0 stopped at 20,000 in place of 18,750): the gate is not neutral to the training, whose
#   randomness the evaluations touch. The first runs (no gate): stopped at 18,750 / 15,000 / 15,000 steps, held
#   out 100 % success each, median 1.41 / 1.22 / 1.12 mm, 6.6 / 5.1 / 4.1 min (0 and 1 beside two other processes).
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
    - tasks.training.callbacks.StopAtTarget: {success: 1.0, median_error: 0.0015, eval_freq: 1250, eval_episodes: 20,
                                          gate: 0.5}
