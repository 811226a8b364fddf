algo: crossq
env_kwargs:
  resample_every_step: true
  reward_weights:
    force_error: 0.0
    relative_error: -1.0
  success_tolerance: 0.1
env_overrides: {}
eval_episodes: 10
recipe: scratch
resumes:
- at: 1797543393.9074302
  from_step: 29707
  steps: 100000
- at: 1797544682.8943703
  from_step: 31859
  steps: 100000
- at: 1797547743.1028101
  from_step: 74228
  steps: 100000
seed: 0
steps: 100000
task: coil-arena
