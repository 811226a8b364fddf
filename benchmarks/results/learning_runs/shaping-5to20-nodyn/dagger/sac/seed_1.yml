task: shaping-5to20-nodyn
recipe: dagger
algo: sac
seed: 1
steps: 1000
total: 1000
demo_steps: 48000
policy: SAC set (2x64, relation) + DAgger on planner (240 episodes)
wall_s: 1044.0
source: 'benchmarks/results/learning.md at 3b09794 (run folder not kept: values at the table''s precision, seed 0''s from
  its shipped agent''s score.yml where that is the same setting, wall times the row''s mean)'
curve: null
scores:
  shaping-5to20-nodyn-dagger-n5:
    setting: shaping-5to20-nodyn-dagger-n5
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 5
    success_rate: null
    final_loss: null
    final_loss_median: null
    normalised_score: 0.908
    to_target_s: null
  shaping-5to20-nodyn-dagger-n10:
    setting: shaping-5to20-nodyn-dagger-n10
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 10
    success_rate: null
    final_loss: null
    final_loss_median: null
    normalised_score: 0.929
    to_target_s: null
  shaping-5to20-nodyn-dagger-n15:
    setting: shaping-5to20-nodyn-dagger-n15
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 15
    success_rate: null
    final_loss: null
    final_loss_median: null
    normalised_score: 0.907
    to_target_s: null
  shaping-5to20-nodyn-dagger-n20:
    setting: shaping-5to20-nodyn-dagger-n20
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 20
    success_rate: null
    final_loss: null
    final_loss_median: null
    normalised_score: 0.882
    to_target_s: null
