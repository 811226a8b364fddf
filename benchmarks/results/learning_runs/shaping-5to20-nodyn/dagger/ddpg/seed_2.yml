task: shaping-5to20-nodyn
recipe: dagger
algo: ddpg
seed: 2
steps: 1000
total: 1000
demo_steps: 48000
policy: DDPG set (2x64, relation) + DAgger on planner (240 episodes)
wall_s: 912.579
source: run folder seed_2/ddpg/MagManTask-shaping-5to20-nodyn-dagger-v0_1
curve:
  steps: [200, 400, 600, 800, 1000]
  reward: [-10325.17276, -12421.185896, -13122.643221, -12731.757764, -12619.720469]
scores:
  shaping-5to20-nodyn-dagger-n5:
    setting: shaping-5to20-nodyn-dagger-n5
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 5
    success_rate: 1.0
    final_loss: 11.643329626128223
    final_loss_median: 11.536678209895822
    normalised_score: 0.9361294433008229
    to_target_s: null
  shaping-5to20-nodyn-dagger-n10:
    setting: shaping-5to20-nodyn-dagger-n10
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 10
    success_rate: 1.0
    final_loss: 11.403503337029374
    final_loss_median: 11.283046761200243
    normalised_score: 0.9413079751180312
    to_target_s: null
  shaping-5to20-nodyn-dagger-n15:
    setting: shaping-5to20-nodyn-dagger-n15
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 15
    success_rate: 1.0
    final_loss: 12.01195751433458
    final_loss_median: 11.884417900949813
    normalised_score: 0.926235140277343
    to_target_s: null
  shaping-5to20-nodyn-dagger-n20:
    setting: shaping-5to20-nodyn-dagger-n20
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 20
    success_rate: 1.0
    final_loss: 13.09217476351929
    final_loss_median: 13.06566989476589
    normalised_score: 0.9125937093319123
    to_target_s: null
