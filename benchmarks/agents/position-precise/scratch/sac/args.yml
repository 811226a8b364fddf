algo: sac
env_kwargs:
  reward_weights:
    distance: -10.0
    finish_closeness: 10.0
env_overrides: {}
eval_episodes: 10
resumes: []
seed: 0
steps: 100000
task: position-precise
recipe: scratch
