algo: tqc
env_kwargs:
  reward_weights:
    distance: -10.0
env_overrides: {}
eval_episodes: 20
recipe: her-fast
resumes: []
seed: 0
steps: 30000
stopped_at_target:
  budget: 30000
  steps: 30000
task: position
