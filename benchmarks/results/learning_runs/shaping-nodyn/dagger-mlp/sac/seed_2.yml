task: shaping-nodyn
recipe: dagger-mlp
algo: sac
seed: 2
steps: 1000
total: 1000
demo_steps: 48000
policy: SAC (2x256) + DAgger on planner (240 episodes)
wall_s: 138.851
source: run folder seed_2/sac/MagManTask-shaping-nodyn-dagger-mlp-v0_1
curve:
  steps: [200, 400, 600, 800, 1000]
  reward: [-10117.846617, -9531.826153, -9934.503895, -10104.53132, -10568.174466]
scores:
  shaping-nodyn-dagger-mlp:
    setting: shaping-nodyn-dagger-mlp
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: null
    success_rate: 0.5
    final_loss: 26.70264033353137
    final_loss_median: 25.232256081947757
    normalised_score: 0.6793504701003149
    to_target_s: null
