task: brownian-coverage
recipe: scratch
algo: sac
seed: 1
steps: 100000
total: 100000
demo_steps: 0
policy: SAC (2x256)
wall_s: 2334.0
source: 'benchmarks/results/learning.md at 3b09794 (run folder not kept: values at the table''s precision, seed 0''s from
  its shipped agent''s score.yml where that is the same setting, wall times the row''s mean)'
curve: null
scores:
  brownian-coverage:
    setting: brownian-coverage
    steps: 100000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: null
    success_rate: 1.0
    final_loss: null
    final_loss_median: null
    normalised_score: null
    to_target_s: 1013.9999999999999
