algo: ddpg
env_kwargs:
  delay: 2
  reward_weights:
    distance: -10.0
env_overrides: {}
eval_episodes: 10
resumes:
- at: 1797353770.0639527
  from_step: 112644
  steps: 150000
seed: 0
steps: 150000
task: position-delay
recipe: scratch
