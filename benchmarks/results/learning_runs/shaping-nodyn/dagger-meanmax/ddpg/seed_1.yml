task: shaping-nodyn
recipe: dagger-meanmax
algo: ddpg
seed: 1
steps: 1000
total: 1000
demo_steps: 48000
policy: DDPG set (2x64) + DAgger on planner (240 episodes)
wall_s: 204.721
source: run folder seed_1/ddpg/MagManTask-shaping-nodyn-dagger-meanmax-v0_1
curve:
  steps: [200, 400, 600, 800, 1000]
  reward: [-11357.408951, -11603.713325, -11423.213033, -12457.947225, -12462.402777]
scores:
  shaping-nodyn-dagger-meanmax:
    setting: shaping-nodyn-dagger-meanmax
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: null
    success_rate: 1.0
    final_loss: 11.565042070556432
    final_loss_median: 11.34368704440633
    normalised_score: 0.9396722959679848
    to_target_s: null
