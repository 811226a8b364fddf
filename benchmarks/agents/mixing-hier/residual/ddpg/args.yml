algo: ddpg
env_kwargs:
  max_episode_steps: 1000
  simulation_mode: coils
env_overrides: {}
eval_episodes: 5
recipe: residual
resumes:
- at: 1797524367.4614975
  from_step: 32
  steps: 30000
- at: 1797525528.9439156
  from_step: 32
  steps: 30000
- at: 1797527073.9031825
  from_step: 10000
  steps: 30000
seed: 0
steps: 30000
task: mixing-hier
