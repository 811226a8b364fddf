study: residual-mined
variant: mined
seed: 2000
task: mixing-hier
recipe: residual
algo: ddpg
hyperparameters:
  env_wrapper:
  - magman_env.wrappers.ReplayStarts:
      seeds:
      - 200024
      - 200036
      - 200046
      - 200063
      - 200073
      - 200074
      - 200077
      - 200096
      - 200117
      - 200125
      - 200126
      - 200134
      - 200140
      - 200146
      - 200147
      - 200148
      - 200151
      - 200157
      - 200169
      - 200176
      - 200178
      - 200179
      - 200183
      - 200225
      - 200243
      - 200266
      - 200270
      - 200285
      share: 0.5
  - magman_env.residual.ResidualAction:
      teacher: arrangement-planner
      scale: 1.0
      residual_cost: 2.0
steps: 60000
wall_s: 994.6
episodes: 20 (pilot seeds 2000-2019)
score: 0.8574
reference: teacher arrangement-planner
reference_score: 0.8421
final_ent_coef: null
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  - 25000
  - 30000
  - 35000
  - 40000
  - 45000
  - 50000
  - 55000
  - 60000
  mean_score:
  - 0.8696
  - 0.8696
  - 0.8693
  - 0.8693
  - 0.87
  - 0.8697
  - 0.8703
  - 0.8703
  - 0.8703
  - 0.8697
  - 0.8689
  - 0.8686
