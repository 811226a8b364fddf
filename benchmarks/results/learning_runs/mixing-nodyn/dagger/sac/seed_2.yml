task: mixing-nodyn
recipe: dagger
algo: sac
seed: 2
steps: 1000
total: 1000
demo_steps: 48000
policy: SAC set (2x64, relation) + DAgger on planner (240 episodes)
wall_s: 624.722
source: run folder seed_2/sac/MagManTask-mixing-nodyn-dagger-v0_1
curve:
  steps: [200, 400, 600, 800, 1000]
  reward: [-3639.739971, -3998.02588, -4022.666488, -4048.456407, -4185.270174]
scores:
  mixing-nodyn-dagger:
    setting: mixing-nodyn-dagger
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: null
    success_rate: 0.9
    final_loss: 10.966360641563579
    final_loss_median: 10.954356606609828
    normalised_score: 0.6823021097202765
    to_target_s: null
  mixing-nodyn-dagger-n4:
    setting: mixing-nodyn-dagger-n4
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {n_red: 2, n_blue: 2}
    n_objects: null
    success_rate: 0.05
    final_loss: 12.116658324642275
    final_loss_median: 12.050951975027647
    normalised_score: 0.4556322245555574
    to_target_s: null
  mixing-nodyn-dagger-n20:
    setting: mixing-nodyn-dagger-n20
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {n_red: 10, n_blue: 10}
    n_objects: null
    success_rate: 0.0
    final_loss: 16.668443104588356
    final_loss_median: 16.38232627886216
    normalised_score: 0.3626347223590818
    to_target_s: null
