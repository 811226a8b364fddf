task: shaping-nodyn
recipe: dagger-half
algo: ddpg
seed: 1
steps: 1000
total: 1000
demo_steps: 24000
policy: DDPG set (2x64, relation) + DAgger on planner (120 episodes)
wall_s: 257.259
source: run folder seed_1/ddpg/MagManTask-shaping-nodyn-dagger-half-v0_1
curve:
  steps: [200, 400, 600, 800, 1000]
  reward: [-11357.408951, -11603.713325, -11423.213033, -12457.947225, -12462.402777]
scores:
  shaping-nodyn-dagger-half:
    setting: shaping-nodyn-dagger-half
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: null
    success_rate: 1.0
    final_loss: 12.4378022421329
    final_loss_median: 11.954656382569304
    normalised_score: 0.9247082008378152
    to_target_s: null
