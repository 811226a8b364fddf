task: shaping-nodyn
recipe: dagger-half
algo: sac
seed: 1
steps: 1000
total: 1000
demo_steps: 24000
policy: SAC set (2x64, relation) + DAgger on planner (120 episodes)
wall_s: 289.91
source: run folder seed_1/sac/MagManTask-shaping-nodyn-dagger-half-v0_1
curve:
  steps: [200, 400, 600, 800, 1000]
  reward: [-11402.524624, -11655.373748, -11482.320919, -12526.884928, -12545.980921]
scores:
  shaping-nodyn-dagger-half:
    setting: shaping-nodyn-dagger-half
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: null
    success_rate: 1.0
    final_loss: 12.827557720567295
    final_loss_median: 12.682000699917019
    normalised_score: 0.9190331006761733
    to_target_s: null
