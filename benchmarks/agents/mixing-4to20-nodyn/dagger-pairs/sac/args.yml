algo: sac
env_kwargs:
  n_blue: 10
  n_red: 10
  simulate_dynamics: false
env_overrides: {}
eval_episodes: 10
resumes: []
seed: 0
steps: 1000
task: mixing-4to20-nodyn
recipe: dagger-pairs
