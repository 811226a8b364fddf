task: shaping-hier-mean
recipe: finetune
algo: sac
seed: 0
steps: 10000
total: 10000
demo_steps: 0
policy: SAC (2x256)
wall_s: 384.0
source: 'benchmarks/results/learning.md at 3b09794 (run folder not kept: values at the table''s precision, seed 0''s from
  its shipped agent''s score.yml where that is the same setting, wall times the row''s mean)'
curve: null
scores:
  shaping-hier-ft:
    setting: shaping-hier-ft
    steps: 10000
    episodes: 20
    first_seed: 1000
    params: {}
    success_rate: 0.55
    final_loss: 25.79044294001261
    final_loss_median: 25.690470874569773
    normalised_score: 0.6949422516855377
    to_target_s: null
