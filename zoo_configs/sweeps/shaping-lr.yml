# A sampled search over SAC's learning rate and batch size on shaping without dynamics, with pruning.
study: shaping-lr
task: shaping-nodyn
algo: sac
n_timesteps: 20000
seeds: [0, 1]
sampler: tpe
n_trials: 12
pruner: median
hyperparams: {learning_starts: 1000}
search_space:
  learning_rate: {type: float, low: 1.0e-5, high: 3.0e-3, log: true}
  batch_size: {type: categorical, choices: [64, 128, 256]}
