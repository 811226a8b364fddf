algo: ddpg
env_kwargs:
  n_objects: 20
  simulate_dynamics: false
env_overrides: {}
eval_episodes: 10
resumes: []
seed: 0
steps: 1000
task: shaping-5to20-nodyn
recipe: dagger
