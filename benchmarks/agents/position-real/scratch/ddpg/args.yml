algo: ddpg
env_kwargs:
  delay: 2
  position_error_std: 0.0007
  reward_weights:
    distance: -10.0
  share_velocity: false
env_overrides: {}
eval_episodes: 10
resumes: []
seed: 0
steps: 150000
task: position-real
recipe: scratch
