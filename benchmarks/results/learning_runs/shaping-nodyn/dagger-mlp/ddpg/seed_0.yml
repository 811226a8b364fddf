task: shaping-nodyn
recipe: dagger-mlp
algo: ddpg
seed: 0
steps: 1000
total: 1000
demo_steps: 48000
policy: DDPG (400-300) + DAgger on planner (240 episodes)
wall_s: 177.457
source: run folder seed_0/ddpg/MagManTask-shaping-nodyn-dagger-mlp-v0_1
curve:
  steps: [200, 400, 600, 800, 1000]
  reward: [-6734.668521, -9386.077158, -9015.515211, -9292.962671, -9726.557121]
scores:
  shaping-nodyn-dagger-mlp:
    setting: shaping-nodyn-dagger-mlp
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: null
    success_rate: 0.5
    final_loss: 28.20140708337979
    final_loss_median: 25.702923463151986
    normalised_score: 0.6575132542263822
    to_target_s: null
