algo: sac
env_kwargs:
  max_episode_steps: 1000
  simulation_mode: coils
env_overrides: {}
eval_episodes: 5
recipe: residual-mined
resumes:
- at: 1797554598.41459
  from_step: 10000
  steps: 60000
seed: 0
steps: 60000
task: mixing-hier
