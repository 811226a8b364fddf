task: mixing-4to20-nodyn
recipe: dagger-pairs
algo: ddpg
seed: 2
steps: 1000
total: 1000
demo_steps: 48000
policy: DDPG set (2x64, pairs) + DAgger on planner (240 episodes)
wall_s: 1383.704
source: run folder seed_2/ddpg/MagManTask-mixing-4to20-nodyn-dagger-v0_1
curve:
  steps: [200, 400, 600, 800, 1000]
  reward: [-4316.196794, -4234.603553, -4227.074572, -4308.539865, -4343.226028]
scores:
  mixing-4to20-nodyn-dagger-n4:
    setting: mixing-4to20-nodyn-dagger-n4
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 4
    success_rate: 0.6
    final_loss: 9.896263823073806
    final_loss_median: 10.54362584830199
    normalised_score: 0.687436370492402
    to_target_s: null
  mixing-4to20-nodyn-dagger-n6:
    setting: mixing-4to20-nodyn-dagger-n6
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 6
    success_rate: 0.95
    final_loss: 9.26655045830288
    final_loss_median: 9.804212868169076
    normalised_score: 0.7645968996042575
    to_target_s: null
  mixing-4to20-nodyn-dagger-n8:
    setting: mixing-4to20-nodyn-dagger-n8
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 8
    success_rate: 0.9
    final_loss: 9.242338302587907
    final_loss_median: 9.306666923000178
    normalised_score: 0.7413996226722313
    to_target_s: null
  mixing-4to20-nodyn-dagger-n10:
    setting: mixing-4to20-nodyn-dagger-n10
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 10
    success_rate: 1.0
    final_loss: 9.362064181240171
    final_loss_median: 9.193113391878091
    normalised_score: 0.7728158055070722
    to_target_s: null
  mixing-4to20-nodyn-dagger-n12:
    setting: mixing-4to20-nodyn-dagger-n12
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 12
    success_rate: 1.0
    final_loss: 9.771054479620485
    final_loss_median: 9.766817064758781
    normalised_score: 0.7683630696460089
    to_target_s: null
  mixing-4to20-nodyn-dagger-n14:
    setting: mixing-4to20-nodyn-dagger-n14
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 14
    success_rate: 1.0
    final_loss: 9.5987898704342
    final_loss_median: 9.642218593784095
    normalised_score: 0.7749006036297825
    to_target_s: null
  mixing-4to20-nodyn-dagger-n16:
    setting: mixing-4to20-nodyn-dagger-n16
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 16
    success_rate: 1.0
    final_loss: 9.848487541033887
    final_loss_median: 10.197290465076273
    normalised_score: 0.7614642116968107
    to_target_s: null
  mixing-4to20-nodyn-dagger-n18:
    setting: mixing-4to20-nodyn-dagger-n18
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 18
    success_rate: 1.0
    final_loss: 10.11327555114479
    final_loss_median: 10.069802403611515
    normalised_score: 0.7458406875521815
    to_target_s: null
  mixing-4to20-nodyn-dagger-n20:
    setting: mixing-4to20-nodyn-dagger-n20
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 20
    success_rate: 1.0
    final_loss: 9.815623297518941
    final_loss_median: 9.849620415410582
    normalised_score: 0.7615270269433332
    to_target_s: null
