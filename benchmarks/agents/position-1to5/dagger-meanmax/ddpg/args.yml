algo: ddpg
env_kwargs:
  n_objects: 5
  reward_weights:
    distance: -10.0
env_overrides: {}
eval_episodes: 10
resumes: []
seed: 0
steps: 1000
task: position-1to5
recipe: dagger-meanmax
