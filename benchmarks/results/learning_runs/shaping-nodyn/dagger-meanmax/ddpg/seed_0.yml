task: shaping-nodyn
recipe: dagger-meanmax
algo: ddpg
seed: 0
steps: 1000
total: 1000
demo_steps: 48000
policy: DDPG set (2x64) + DAgger on planner (240 episodes)
wall_s: 233.1
source: run folder seed_0/ddpg/MagManTask-shaping-nodyn-dagger-meanmax-v0_1
curve:
  steps: [200, 400, 600, 800, 1000]
  reward: [-6734.668521, -9386.077158, -9015.515211, -9292.962671, -9726.557121]
scores:
  shaping-nodyn-dagger-meanmax:
    setting: shaping-nodyn-dagger-meanmax
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: null
    success_rate: 1.0
    final_loss: 13.591046539100603
    final_loss_median: 12.77278670194196
    normalised_score: 0.9066156207001898
    to_target_s: null
