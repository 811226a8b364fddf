# The source's comparison (appendix B.1): algorithm x architecture, 3 seeds each.
study: position-arch
task: position
n_timesteps: 30000
seeds: [0, 1, 2]
eval_episodes: 5
hyperparams: {learning_starts: 1000}
grid:
  algo: [sac, ddpg]
  net_arch: [[32, 64, 32], [256, 256, 256]]
