task: shaping-5to15-nodyn
recipe: dagger
algo: ddpg
seed: 0
steps: 1000
total: 1000
demo_steps: 48000
policy: DDPG set (2x64, relation) + DAgger on planner (240 episodes)
wall_s: 484.921
source: run folder seed_0/ddpg/MagManTask-shaping-5to15-nodyn-dagger-v0_1
curve:
  steps: [200, 400, 600, 800, 1000]
  reward: [-10300.967516, -9194.835789, -8821.56435, -9534.68466, -10065.681469]
scores:
  shaping-5to15-nodyn-dagger-n20:
    setting: shaping-5to15-nodyn-dagger-n20
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {n_objects: 20}
    n_objects: null
    success_rate: 1.0
    final_loss: 11.814947138313856
    final_loss_median: 11.637130604931452
    normalised_score: 0.9304954747420264
    to_target_s: null
