task: shaping-nodyn
recipe: dagger-meanmax
algo: ddpg
seed: 2
steps: 1000
total: 1000
demo_steps: 48000
policy: DDPG set (2x64) + DAgger on planner (240 episodes)
wall_s: 205.212
source: run folder seed_2/ddpg/MagManTask-shaping-nodyn-dagger-meanmax-v0_1
curve:
  steps: [200, 400, 600, 800, 1000]
  reward: [-10172.642732, -9531.525074, -9932.004203, -10081.92389, -10563.871546]
scores:
  shaping-nodyn-dagger-meanmax:
    setting: shaping-nodyn-dagger-meanmax
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: null
    success_rate: 1.0
    final_loss: 14.19292751539138
    final_loss_median: 14.0989699052416
    normalised_score: 0.8961920916286912
    to_target_s: null
