task: shaping-nodyn
recipe: dagger-meanmax
algo: sac
seed: 1
steps: 1000
total: 1000
demo_steps: 48000
policy: SAC set (2x64) + DAgger on planner (240 episodes)
wall_s: 250.369
source: run folder seed_1/sac/MagManTask-shaping-nodyn-dagger-meanmax-v0_1
curve:
  steps: [200, 400, 600, 800, 1000]
  reward: [-11402.524624, -11655.373748, -11482.320919, -12526.884928, -12545.980921]
scores:
  shaping-nodyn-dagger-meanmax:
    setting: shaping-nodyn-dagger-meanmax
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: null
    success_rate: 1.0
    final_loss: 14.386653400270983
    final_loss_median: 13.222755900062149
    normalised_score: 0.8926808469280589
    to_target_s: null
