algo: tqc
env_kwargs:
  resample_every_step: true
  reward_weights:
    force_error: 0.0
    relative_error: -1.0
  success_tolerance: 0.1
env_overrides: {}
eval_episodes: 10
recipe: scratch
resumes: []
seed: 0
steps: 100000
task: coil-arena
