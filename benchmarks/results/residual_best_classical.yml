mixing:
  controller: arrangement
  score: 0.8798
shaping:
  controller: arrangement
  score: 0.9988
