task: mixing-nodyn
recipe: dagger
algo: ddpg
seed: 1
steps: 1000
total: 1000
demo_steps: 48000
policy: DDPG set (2x64, relation) + DAgger on planner (240 episodes)
wall_s: 484.589
source: run folder seed_1/ddpg/MagManTask-mixing-nodyn-dagger-v0_1
curve:
  steps: [200, 400, 600, 800, 1000]
  reward: [-3795.29695, -4023.076081, -3961.442825, -4060.146567, -4249.438065]
scores:
  mixing-nodyn-dagger:
    setting: mixing-nodyn-dagger
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: null
    success_rate: 0.8
    final_loss: 11.435920456341751
    final_loss_median: 11.347637512419517
    normalised_score: 0.6523389637552686
    to_target_s: null
  mixing-nodyn-dagger-n4:
    setting: mixing-nodyn-dagger-n4
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {n_red: 2, n_blue: 2}
    n_objects: null
    success_rate: 0.2
    final_loss: 11.437039254401821
    final_loss_median: 12.004986879122903
    normalised_score: 0.5117528225179575
    to_target_s: null
  mixing-nodyn-dagger-n20:
    setting: mixing-nodyn-dagger-n20
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {n_red: 10, n_blue: 10}
    n_objects: null
    success_rate: 0.0
    final_loss: 15.799268906346388
    final_loss_median: 15.599998591591275
    normalised_score: 0.41364102834761385
    to_target_s: null
