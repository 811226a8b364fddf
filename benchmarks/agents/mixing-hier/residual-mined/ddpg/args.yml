algo: ddpg
env_kwargs:
  max_episode_steps: 1000
  simulation_mode: coils
env_overrides: {}
eval_episodes: 5
recipe: residual-mined
resumes: []
seed: 0
steps: 60000
task: mixing-hier
