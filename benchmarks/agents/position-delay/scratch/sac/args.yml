algo: sac
env_kwargs:
  delay: 2
  reward_weights:
    distance: -10.0
env_overrides: {}
eval_episodes: 10
resumes: []
seed: 0
steps: 150000
task: position-delay
recipe: scratch
