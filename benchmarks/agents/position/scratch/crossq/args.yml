algo: crossq
env_kwargs:
  reward_weights:
    distance: -10.0
env_overrides: {}
eval_episodes: 10
recipe: scratch
resumes: []
seed: 0
steps: 100000
task: position
