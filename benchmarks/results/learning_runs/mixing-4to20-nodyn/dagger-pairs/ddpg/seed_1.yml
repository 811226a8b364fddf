task: mixing-4to20-nodyn
recipe: dagger-pairs
algo: ddpg
seed: 1
steps: 1000
total: 1000
demo_steps: 48000
policy: DDPG set (2x64, pairs) + DAgger on planner (240 episodes)
wall_s: 1523.404
source: run folder seed_1/ddpg/MagManTask-mixing-4to20-nodyn-dagger-v0_1
curve:
  steps: [200, 400, 600, 800, 1000]
  reward: [-4331.063985, -4169.62048, -4333.035155, -4054.113313, -4192.888072]
scores:
  mixing-4to20-nodyn-dagger-n4:
    setting: mixing-4to20-nodyn-dagger-n4
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 4
    success_rate: 0.7
    final_loss: 8.982977708607475
    final_loss_median: 7.915465539900219
    normalised_score: 0.7721127214778963
    to_target_s: null
  mixing-4to20-nodyn-dagger-n6:
    setting: mixing-4to20-nodyn-dagger-n6
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 6
    success_rate: 0.95
    final_loss: 9.299283514192801
    final_loss_median: 9.864012233675636
    normalised_score: 0.7670128374640327
    to_target_s: null
  mixing-4to20-nodyn-dagger-n8:
    setting: mixing-4to20-nodyn-dagger-n8
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 8
    success_rate: 0.9
    final_loss: 9.703184941284494
    final_loss_median: 9.685866321906408
    normalised_score: 0.7120769036085609
    to_target_s: null
  mixing-4to20-nodyn-dagger-n10:
    setting: mixing-4to20-nodyn-dagger-n10
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 10
    success_rate: 1.0
    final_loss: 9.736280357454943
    final_loss_median: 9.76454110476541
    normalised_score: 0.749103416903722
    to_target_s: null
  mixing-4to20-nodyn-dagger-n12:
    setting: mixing-4to20-nodyn-dagger-n12
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 12
    success_rate: 1.0
    final_loss: 9.776561103939311
    final_loss_median: 9.920112489981012
    normalised_score: 0.767757133571667
    to_target_s: null
  mixing-4to20-nodyn-dagger-n14:
    setting: mixing-4to20-nodyn-dagger-n14
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 14
    success_rate: 1.0
    final_loss: 9.866140334748426
    final_loss_median: 9.709129172310522
    normalised_score: 0.7592877120291299
    to_target_s: null
  mixing-4to20-nodyn-dagger-n16:
    setting: mixing-4to20-nodyn-dagger-n16
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 16
    success_rate: 1.0
    final_loss: 9.730967971886523
    final_loss_median: 9.894704962952234
    normalised_score: 0.7686901546013363
    to_target_s: null
  mixing-4to20-nodyn-dagger-n18:
    setting: mixing-4to20-nodyn-dagger-n18
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 18
    success_rate: 1.0
    final_loss: 9.889314198629794
    final_loss_median: 10.034305547572565
    normalised_score: 0.7588113772948335
    to_target_s: null
  mixing-4to20-nodyn-dagger-n20:
    setting: mixing-4to20-nodyn-dagger-n20
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 20
    success_rate: 1.0
    final_loss: 9.867707162287424
    final_loss_median: 9.847074346432695
    normalised_score: 0.7584559044994008
    to_target_s: null
