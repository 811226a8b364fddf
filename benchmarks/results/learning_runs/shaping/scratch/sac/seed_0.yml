task: shaping
recipe: scratch
algo: sac
seed: 0
steps: 300000
total: 300000
demo_steps: 0
policy: SAC (2x256)
wall_s: 9576.0
source: 'benchmarks/results/learning.md at 3b09794 (run folder not kept: values at the table''s precision, seed 0''s from
  its shipped agent''s score.yml where that is the same setting, wall times the row''s mean)'
curve: null
scores:
  shaping:
    setting: shaping
    steps: 300000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: null
    success_rate: 0.9
    final_loss: 21.887150269284056
    final_loss_median: 20.837230994259784
    normalised_score: 0.7617136430774578
    to_target_s: null
