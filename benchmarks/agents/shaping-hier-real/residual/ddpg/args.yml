algo: ddpg
env_kwargs:
  delay: 2
  max_episode_steps: 1000
  position_error_std: 0.0007
  simulation_mode: coils
env_overrides: {}
eval_episodes: 5
recipe: residual
resumes: []
seed: 0
steps: 20000
task: shaping-hier-real
