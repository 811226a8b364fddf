mixing:
  controller: arrangement
  score: 0.8798
mixing-hier:
  controller: arrangement-planner
  score: 0.8769
shaping:
  controller: arrangement
  score: 0.9988
shaping-hier:
  controller: arrangement-planner
  score: 0.9985
shaping-hier-real:
  controller: arrangement-planner
  score: 0.9915
shaping-nodyn:
  controller: arrangement
  score: 0.9988
