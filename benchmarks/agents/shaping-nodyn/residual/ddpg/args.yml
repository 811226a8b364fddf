algo: ddpg
env_kwargs:
  simulate_dynamics: false
env_overrides: {}
eval_episodes: 5
recipe: residual
resumes: []
seed: 0
steps: 30000
task: shaping-nodyn
