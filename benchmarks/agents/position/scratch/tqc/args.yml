algo: tqc
env_kwargs:
  reward_weights:
    distance: -10.0
env_overrides: {}
eval_episodes: 10
recipe: scratch
resumes:
- at: 1798112387.0013742
  from_step: 3911
  steps: 100000
- at: 1798113763.783629
  from_step: 34059
  steps: 100000
- at: 1798114881.556896
  from_step: 50737
  steps: 100000
seed: 0
steps: 100000
task: position
