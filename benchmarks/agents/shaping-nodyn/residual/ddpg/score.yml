task: shaping-nodyn
recipe: residual
algo: ddpg
seed: 0
steps: 30000
episodes: 20
first_seed: 1000
normalised_score: 0.9988
teacher:
  policy: arrangement
  normalised_score: 0.9988
classical:
  policy: gradient
  normalised_score: 0.9795
