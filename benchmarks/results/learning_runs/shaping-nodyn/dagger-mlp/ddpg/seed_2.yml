task: shaping-nodyn
recipe: dagger-mlp
algo: ddpg
seed: 2
steps: 1000
total: 1000
demo_steps: 48000
policy: DDPG (400-300) + DAgger on planner (240 episodes)
wall_s: 169.257
source: run folder seed_2/ddpg/MagManTask-shaping-nodyn-dagger-mlp-v0_1
curve:
  steps: [200, 400, 600, 800, 1000]
  reward: [-10172.642732, -9531.525074, -9932.004203, -10081.92389, -10563.871546]
scores:
  shaping-nodyn-dagger-mlp:
    setting: shaping-nodyn-dagger-mlp
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: null
    success_rate: 0.35
    final_loss: 31.621800391194284
    final_loss_median: 28.006891966862018
    normalised_score: 0.5928151329655871
    to_target_s: null
