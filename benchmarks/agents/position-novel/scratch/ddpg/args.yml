algo: ddpg
env_kwargs:
  reward_weights:
    distance: -10.0
  share_velocity: false
env_overrides: {}
eval_episodes: 10
resumes: []
seed: 0
steps: 150000
task: position-novel
recipe: scratch
