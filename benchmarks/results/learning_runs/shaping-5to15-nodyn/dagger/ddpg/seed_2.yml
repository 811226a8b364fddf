task: shaping-5to15-nodyn
recipe: dagger
algo: ddpg
seed: 2
steps: 1000
total: 1000
demo_steps: 48000
policy: DDPG set (2x64, relation) + DAgger on planner (240 episodes)
wall_s: 417.832
source: run folder seed_2/ddpg/MagManTask-shaping-5to15-nodyn-dagger-v0_1
curve:
  steps: [200, 400, 600, 800, 1000]
  reward: [-11767.911132, -10995.775698, -10910.546943, -10871.907951, -10502.343598]
scores:
  shaping-5to15-nodyn-dagger-n20:
    setting: shaping-5to15-nodyn-dagger-n20
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {n_objects: 20}
    n_objects: null
    success_rate: 1.0
    final_loss: 13.815801617453321
    final_loss_median: 13.613913272241753
    normalised_score: 0.897164130444861
    to_target_s: null
