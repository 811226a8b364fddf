algo: sac
env_kwargs:
  max_episode_steps: 1000
  simulation_mode: coils
env_overrides: {}
eval_episodes: 10
resumes: []
seed: 0
steps: 100
task: mixing-hier
recipe: dagger
