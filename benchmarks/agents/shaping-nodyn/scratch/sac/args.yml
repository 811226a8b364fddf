algo: sac
env_kwargs:
  simulate_dynamics: false
env_overrides: {}
eval_episodes: 10
resumes: []
seed: 0
steps: 100000
task: shaping-nodyn
recipe: scratch
