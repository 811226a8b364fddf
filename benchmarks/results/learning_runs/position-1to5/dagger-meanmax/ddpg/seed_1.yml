task: position-1to5
recipe: dagger-meanmax
algo: ddpg
seed: 1
steps: 1000
total: 1000
demo_steps: 23253
policy: DDPG set (2x64) + DAgger on pid (200 episodes)
wall_s: 348.0
source: 'benchmarks/results/learning.md at 3b09794 (run folder not kept: values at the table''s precision, seed 0''s from
  its shipped agent''s score.yml where that is the same setting, wall times the row''s mean)'
curve: null
scores:
  position-1to5-dagger-n1:
    setting: position-1to5-dagger-n1
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 1
    success_rate: 1.0
    final_loss: null
    final_loss_median: null
    normalised_score: null
    to_target_s: 6.0
  position-1to5-dagger-n2:
    setting: position-1to5-dagger-n2
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 2
    success_rate: 1.0
    final_loss: null
    final_loss_median: null
    normalised_score: null
    to_target_s: 6.0
  position-1to5-dagger-n3:
    setting: position-1to5-dagger-n3
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 3
    success_rate: 1.0
    final_loss: null
    final_loss_median: null
    normalised_score: null
    to_target_s: 6.0
  position-1to5-dagger-n4:
    setting: position-1to5-dagger-n4
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 4
    success_rate: 1.0
    final_loss: null
    final_loss_median: null
    normalised_score: null
    to_target_s: 6.0
  position-1to5-dagger-n5:
    setting: position-1to5-dagger-n5
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: 5
    success_rate: 1.0
    final_loss: null
    final_loss_median: null
    normalised_score: null
    to_target_s: 6.0
