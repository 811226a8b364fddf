task: mixing-nodyn
recipe: dagger
algo: sac
seed: 1
steps: 1000
total: 1000
demo_steps: 48000
policy: SAC set (2x64, relation) + DAgger on planner (240 episodes)
wall_s: 552.697
source: run folder seed_1/sac/MagManTask-mixing-nodyn-dagger-v0_1
curve:
  steps: [200, 400, 600, 800, 1000]
  reward: [-3793.651409, -4022.5761, -3959.899142, -4053.7987, -4247.823296]
scores:
  mixing-nodyn-dagger:
    setting: mixing-nodyn-dagger
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: null
    success_rate: 0.9
    final_loss: 10.742495586868538
    final_loss_median: 10.674804468721824
    normalised_score: 0.6962068466570489
    to_target_s: null
  mixing-nodyn-dagger-n4:
    setting: mixing-nodyn-dagger-n4
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {n_red: 2, n_blue: 2}
    n_objects: null
    success_rate: 0.05
    final_loss: 12.324008028622304
    final_loss_median: 12.394441281690353
    normalised_score: 0.42375145637863837
    to_target_s: null
  mixing-nodyn-dagger-n20:
    setting: mixing-nodyn-dagger-n20
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {n_red: 10, n_blue: 10}
    n_objects: null
    success_rate: 0.0
    final_loss: 16.090806414352013
    final_loss_median: 16.02909173500709
    normalised_score: 0.3970379259985802
    to_target_s: null
