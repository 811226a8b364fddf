algo: sac
env_kwargs:
  observe_coverage: true
env_overrides: {}
eval_episodes: 10
resumes: []
seed: 0
steps: 100000
task: brownian-coverage
