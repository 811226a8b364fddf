task: shaping-nodyn
recipe: dagger-mlp
algo: ddpg
seed: 1
steps: 1000
total: 1000
demo_steps: 48000
policy: DDPG (400-300) + DAgger on planner (240 episodes)
wall_s: 185.33
source: run folder seed_1/ddpg/MagManTask-shaping-nodyn-dagger-mlp-v0_1
curve:
  steps: [200, 400, 600, 800, 1000]
  reward: [-11357.408951, -11603.713325, -11423.213033, -12457.947225, -12462.402777]
scores:
  shaping-nodyn-dagger-mlp:
    setting: shaping-nodyn-dagger-mlp
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: null
    success_rate: 0.35
    final_loss: 31.081426617464263
    final_loss_median: 31.636401771915892
    normalised_score: 0.6090559740284123
    to_target_s: null
