# A short learning benchmark (benchmarks/README-style figure): SAC vs DDPG on shaping without dynamics,
# 2 seeds, 8000 steps each; `make sweep SWEEP=zoo_configs/sweeps/bench-shaping-nodyn.yml WORKERS=2` then
# `make report STUDY=bench-shaping-nodyn`.
study: bench-shaping-nodyn
task: shaping-nodyn
n_timesteps: 8000
seeds: [0, 1]
eval_episodes: 3
eval_freq: 1000
hyperparams: {learning_starts: 500}
grid:
  algo: [sac, ddpg]
  net_arch: [[64, 64]]
