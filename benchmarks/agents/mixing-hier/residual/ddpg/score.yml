task: mixing-hier
recipe: residual
algo: ddpg
seed: 0
steps: 30000
episodes: 20
first_seed: 1000
normalised_score: 0.8765
teacher:
  policy: arrangement-planner
  normalised_score: 0.8769
classical:
  policy: planner
  normalised_score: 0.702
