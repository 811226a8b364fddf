algo: sac
env_kwargs:
  observe_coverage: true
  reward_weights:
    action: -1.0
    coverage_gain: 0.0
    coverage_growth: -1.0
    proximity: -1.0
env_overrides: {}
eval_episodes: 10
resumes: []
seed: 0
steps: 100000
task: brownian-coverage
recipe: scratch
