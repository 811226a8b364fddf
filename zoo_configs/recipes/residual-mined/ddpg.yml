# Recipe "residual-mined" (issue 29; tasks/catalogue/recipes.py): the residual recipe (zoo_configs/recipes/residual/)
# trained on a set rich in the episodes where its teacher fails. RL Baselines3 Zoo format, keyed by the task's id;
# `make train TASK=mixing-hier RECIPE=residual-mined` reads it (rl_zoo3 too, with the residual recipe's
# --gym-packages).
# mixing-hier, at 16 sub-steps: the arrangement planner leaves two balls sent head on along one line pushing
# against each other for the rest of the episode in 28 of 300 training episodes (benchmarks/jam_seeds.py,
# seeds 200000-200299; 0.692 against 0.874 in the others). Decisions, piloted on seed 2000 (the residual-mined
# study of benchmarks/results/ablation.md; pilot episodes 2000-2019, teacher 0.842):
# - magman_env.wrappers.ReplayStarts: half of the unseeded resets (training, and the eval callback's returns)
#   start one of those 28 episodes again; the scored episodes (the harness's seeds) are the task's own;
# - the residual bounded by a decision's whole 5 mm reach (scale 1; the residual recipe's 0.1 cannot push a
#   stuck ball aside), the residual cost 2 as there;
# - Ornstein-Uhlenbeck exploration, std 0.3 of the residual's range: a push held over many decisions (pilot:
#   0.844, the normal noise of the residual recipe at scale 1 without jam starts 0.842);
# - the pull toward the teacher 1 throughout (the residual recipe's 10 held the agent at the teacher, 0.844;
#   decayed to 0 it collapsed, 0.398): pilot 0.861, one of the two jams of the pilot episodes cleared
#   (0.524 -> 0.872);
# - 60,000 decisions (the issue allows 100k and 60 min; the pilot took 15.5 min beside another run).
MagManTask/mixing-hier-v0:
  n_timesteps: !!float 6e4
  policy: "ResidualPolicy"
  learning_rate: !!float 3e-4
  buffer_size: 300000
  batch_size: 256
  learning_starts: 1000
  gamma: 0.99
  tau: 0.005
  train_freq: 1
  gradient_steps: 1
  noise_type: "ornstein-uhlenbeck"
  noise_std: 0.3
  callback:
    - tasks.training.callbacks.ActorWarmup: {steps: 10000}
  normalize: "dict(norm_obs=True, norm_reward=True)"
  policy_kwargs: "dict(net_arch=[64, 64], teacher_pull=1.0)"
  env_wrapper:
    - magman_env.wrappers.ReplayStarts:
        seeds: [200024, 200036, 200046, 200063, 200073, 200074, 200077, 200096, 200117, 200125, 200126, 200134,
                200140, 200146, 200147, 200148, 200151, 200157, 200169, 200176, 200178, 200179, 200183, 200225,
                200243, 200266, 200270, 200285]
        share: 0.5
    - magman_env.residual.ResidualAction: {teacher: arrangement-planner, scale: 1.0, residual_cost: 2.0}
