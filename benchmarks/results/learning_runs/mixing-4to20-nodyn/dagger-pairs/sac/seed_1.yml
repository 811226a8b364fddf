task: mixing-4to20-nodyn
recipe: dagger-pairs
algo: sac
seed: 1
steps: 1000
total: 1000
demo_steps: 48000
policy: SAC set (2x64, pairs) + DAgger on planner (240 episodes)
wall_s: 2016.0
source: 'benchmarks/results/learning.md at 3b09794 (run folder not kept: values at the table''s precision, seed 0''s from
  its shipped agent''s score.yml where that is the same setting, wall times the row''s mean)'
curve: null
scores:
  mixing-4to20-nodyn-dagger-n4:
    setting: mixing-4to20-nodyn-dagger-n4
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 4
    success_rate: null
    final_loss: null
    final_loss_median: null
    normalised_score: 0.797
    to_target_s: null
  mixing-4to20-nodyn-dagger-n6:
    setting: mixing-4to20-nodyn-dagger-n6
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 6
    success_rate: null
    final_loss: null
    final_loss_median: null
    normalised_score: 0.714
    to_target_s: null
  mixing-4to20-nodyn-dagger-n8:
    setting: mixing-4to20-nodyn-dagger-n8
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 8
    success_rate: null
    final_loss: null
    final_loss_median: null
    normalised_score: 0.663
    to_target_s: null
  mixing-4to20-nodyn-dagger-n10:
    setting: mixing-4to20-nodyn-dagger-n10
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 10
    success_rate: null
    final_loss: null
    final_loss_median: null
    normalised_score: 0.758
    to_target_s: null
  mixing-4to20-nodyn-dagger-n12:
    setting: mixing-4to20-nodyn-dagger-n12
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 12
    success_rate: null
    final_loss: null
    final_loss_median: null
    normalised_score: 0.761
    to_target_s: null
  mixing-4to20-nodyn-dagger-n14:
    setting: mixing-4to20-nodyn-dagger-n14
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 14
    success_rate: null
    final_loss: null
    final_loss_median: null
    normalised_score: 0.758
    to_target_s: null
  mixing-4to20-nodyn-dagger-n16:
    setting: mixing-4to20-nodyn-dagger-n16
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 16
    success_rate: null
    final_loss: null
    final_loss_median: null
    normalised_score: 0.762
    to_target_s: null
  mixing-4to20-nodyn-dagger-n18:
    setting: mixing-4to20-nodyn-dagger-n18
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 18
    success_rate: null
    final_loss: null
    final_loss_median: null
    normalised_score: 0.751
    to_target_s: null
  mixing-4to20-nodyn-dagger-n20:
    setting: mixing-4to20-nodyn-dagger-n20
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 20
    success_rate: null
    final_loss: null
    final_loss_median: null
    normalised_score: 0.764
    to_target_s: null
