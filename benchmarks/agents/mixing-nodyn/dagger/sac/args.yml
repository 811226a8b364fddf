algo: sac
env_kwargs:
  simulate_dynamics: false
env_overrides: {}
eval_episodes: 10
resumes: []
seed: 0
steps: 1000
task: mixing-nodyn
recipe: dagger
