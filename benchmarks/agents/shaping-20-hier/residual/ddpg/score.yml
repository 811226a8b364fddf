task: shaping-20-hier
recipe: residual
algo: ddpg
seed: 0
steps: 20000
episodes: 20
first_seed: 1000
normalised_score: 0.9937
teacher:
  policy: arrangement-planner
  normalised_score: 0.9937
classical:
  policy: planner
  normalised_score: 0.9232
