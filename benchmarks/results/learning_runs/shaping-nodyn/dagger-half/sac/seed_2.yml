task: shaping-nodyn
recipe: dagger-half
algo: sac
seed: 2
steps: 1000
total: 1000
demo_steps: 24000
policy: SAC set (2x64, relation) + DAgger on planner (120 episodes)
wall_s: 251.327
source: run folder seed_2/sac/MagManTask-shaping-nodyn-dagger-half-v0_1
curve:
  steps: [200, 400, 600, 800, 1000]
  reward: [-10117.846617, -9531.826153, -9934.503895, -10104.53132, -10568.174466]
scores:
  shaping-nodyn-dagger-half:
    setting: shaping-nodyn-dagger-half
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: null
    success_rate: 1.0
    final_loss: 12.796408220067956
    final_loss_median: 11.92874090537117
    normalised_score: 0.9191371887735589
    to_target_s: null
