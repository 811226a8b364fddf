task: shaping-nodyn
recipe: dagger-half
algo: ddpg
seed: 0
steps: 1000
total: 1000
demo_steps: 24000
policy: DDPG set (2x64, relation) + DAgger on planner (120 episodes)
wall_s: 239.144
source: run folder seed_0/ddpg/MagManTask-shaping-nodyn-dagger-half-v0_1
curve:
  steps: [200, 400, 600, 800, 1000]
  reward: [-6734.668521, -9386.077158, -9015.515211, -9292.962671, -9726.557121]
scores:
  shaping-nodyn-dagger-half:
    setting: shaping-nodyn-dagger-half
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: null
    success_rate: 1.0
    final_loss: 12.100997668110958
    final_loss_median: 11.381710575004572
    normalised_score: 0.9321219331905157
    to_target_s: null
