task: coil-arena
recipe: scratch
algo: ddpg
seed: 1
steps: 100000
total: 100000
demo_steps: 0
policy: DDPG (400-300)
wall_s: 2484.0
source: 'benchmarks/results/learning.md at 3b09794 (run folder not kept: values at the table''s precision, seed 0''s from
  its shipped agent''s score.yml where that is the same setting, wall times the row''s mean)'
curve: null
scores:
  coil-arena:
    setting: coil-arena
    steps: 100000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: null
    success_rate: null
    final_loss: null
    final_loss_median: 0.0365
    normalised_score: null
    to_target_s: 245.99999999999997
