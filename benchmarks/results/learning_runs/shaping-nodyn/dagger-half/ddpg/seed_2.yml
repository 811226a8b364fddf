task: shaping-nodyn
recipe: dagger-half
algo: ddpg
seed: 2
steps: 1000
total: 1000
demo_steps: 24000
policy: DDPG set (2x64, relation) + DAgger on planner (120 episodes)
wall_s: 236.418
source: run folder seed_2/ddpg/MagManTask-shaping-nodyn-dagger-half-v0_1
curve:
  steps: [200, 400, 600, 800, 1000]
  reward: [-10172.642732, -9531.525074, -9932.004203, -10081.92389, -10563.871546]
scores:
  shaping-nodyn-dagger-half:
    setting: shaping-nodyn-dagger-half
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: null
    success_rate: 1.0
    final_loss: 11.750566402516425
    final_loss_median: 11.014742709107244
    normalised_score: 0.9377322595564236
    to_target_s: null
