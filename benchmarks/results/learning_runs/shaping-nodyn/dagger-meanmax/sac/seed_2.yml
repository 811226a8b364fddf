task: shaping-nodyn
recipe: dagger-meanmax
algo: sac
seed: 2
steps: 1000
total: 1000
demo_steps: 48000
policy: SAC set (2x64) + DAgger on planner (240 episodes)
wall_s: 260.799
source: run folder seed_2/sac/MagManTask-shaping-nodyn-dagger-meanmax-v0_1
curve:
  steps: [200, 400, 600, 800, 1000]
  reward: [-10117.846617, -9531.826153, -9934.503895, -10104.53132, -10568.174466]
scores:
  shaping-nodyn-dagger-meanmax:
    setting: shaping-nodyn-dagger-meanmax
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: null
    success_rate: 1.0
    final_loss: 15.549083448819065
    final_loss_median: 14.416649901092116
    normalised_score: 0.8734839261320257
    to_target_s: null
