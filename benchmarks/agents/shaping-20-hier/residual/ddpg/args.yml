algo: ddpg
env_kwargs:
  max_episode_steps: 1000
  n_objects: 20
  simulation_mode: coils
env_overrides: {}
eval_episodes: 5
recipe: residual
resumes: []
seed: 0
steps: 20000
task: shaping-20-hier
