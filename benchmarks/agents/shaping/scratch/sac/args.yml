algo: sac
env_kwargs: {}
env_overrides: {}
eval_episodes: 10
resumes:
- at: 1797329252.6057827
  from_step: 74962
  steps: 300000
- at: 1797330907.440221
  from_step: 85554
  steps: 300000
- at: 1797334933.0535731
  from_step: 110554
  steps: 300000
seed: 0
steps: 300000
task: shaping
recipe: scratch
