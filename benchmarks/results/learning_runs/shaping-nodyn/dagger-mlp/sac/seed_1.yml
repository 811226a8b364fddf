task: shaping-nodyn
recipe: dagger-mlp
algo: sac
seed: 1
steps: 1000
total: 1000
demo_steps: 48000
policy: SAC (2x256) + DAgger on planner (240 episodes)
wall_s: 142.323
source: run folder seed_1/sac/MagManTask-shaping-nodyn-dagger-mlp-v0_1
curve:
  steps: [200, 400, 600, 800, 1000]
  reward: [-11402.524624, -11655.373748, -11482.320919, -12526.884928, -12545.980921]
scores:
  shaping-nodyn-dagger-mlp:
    setting: shaping-nodyn-dagger-mlp
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: null
    success_rate: 0.45
    final_loss: 28.786348085844132
    final_loss_median: 26.542461573596945
    normalised_score: 0.6462383776977862
    to_target_s: null
