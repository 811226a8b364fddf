task: mixing-nodyn
recipe: dagger
algo: ddpg
seed: 2
steps: 1000
total: 1000
demo_steps: 48000
policy: DDPG set (2x64, relation) + DAgger on planner (240 episodes)
wall_s: 509.757
source: run folder seed_2/ddpg/MagManTask-mixing-nodyn-dagger-v0_1
curve:
  steps: [200, 400, 600, 800, 1000]
  reward: [-3654.282553, -4006.547029, -4022.02739, -4048.126498, -4187.054818]
scores:
  mixing-nodyn-dagger:
    setting: mixing-nodyn-dagger
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: null
    success_rate: 0.95
    final_loss: 10.532721215715958
    final_loss_median: 10.583478489234368
    normalised_score: 0.7117204208055119
    to_target_s: null
  mixing-nodyn-dagger-n4:
    setting: mixing-nodyn-dagger-n4
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {n_red: 2, n_blue: 2}
    n_objects: null
    success_rate: 0.1
    final_loss: 11.363626990639782
    final_loss_median: 11.606969553577319
    normalised_score: 0.5275230126210488
    to_target_s: null
  mixing-nodyn-dagger-n20:
    setting: mixing-nodyn-dagger-n20
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {n_red: 10, n_blue: 10}
    n_objects: null
    success_rate: 0.0
    final_loss: 16.59489942386561
    final_loss_median: 16.48907609737211
    normalised_score: 0.3666210972336992
    to_target_s: null
