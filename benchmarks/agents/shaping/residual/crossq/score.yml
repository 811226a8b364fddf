task: shaping
recipe: residual
algo: crossq
seed: 0
steps: 30000
episodes: 20
first_seed: 1000
normalised_score: 0.9779
teacher:
  policy: gradient
  normalised_score: 0.9778
classical:
  policy: gradient
  normalised_score: 0.9778
