task: shaping-5to15-nodyn
recipe: dagger
algo: ddpg
seed: 1
steps: 1000
total: 1000
demo_steps: 48000
policy: DDPG set (2x64, relation) + DAgger on planner (240 episodes)
wall_s: 461.009
source: run folder seed_1/ddpg/MagManTask-shaping-5to15-nodyn-dagger-v0_1
curve:
  steps: [200, 400, 600, 800, 1000]
  reward: [-12031.532554, -9901.478764, -10862.121691, -11376.886701, -11161.769839]
scores:
  shaping-5to15-nodyn-dagger-n20:
    setting: shaping-5to15-nodyn-dagger-n20
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {n_objects: 20}
    n_objects: null
    success_rate: 1.0
    final_loss: 12.148189912115532
    final_loss_median: 11.552635939120385
    normalised_score: 0.9249106514375507
    to_target_s: null
