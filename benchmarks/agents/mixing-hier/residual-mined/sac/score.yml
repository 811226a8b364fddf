task: mixing-hier
recipe: residual-mined
algo: sac
seed: 0
steps: 60000
episodes: 20
first_seed: 1000
normalised_score: 0.8762
teacher:
  policy: arrangement-planner
  normalised_score: 0.8399
classical:
  policy: planner
  normalised_score: 0.7009
