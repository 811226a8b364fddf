task: shaping-nodyn
recipe: set
algo: sac
seed: 0
steps: 50000
total: 50000
demo_steps: 0
policy: SAC set (2x64)
wall_s: 5256.0
source: 'benchmarks/results/learning.md at 3b09794 (run folder not kept: values at the table''s precision, seed 0''s from
  its shipped agent''s score.yml where that is the same setting, wall times the row''s mean)'
curve: null
scores:
  shaping-nodyn-set:
    setting: shaping-nodyn-set
    steps: 50000
    episodes: 20
    first_seed: 1000
    params: {}
    success_rate: 0.2
    final_loss: 36.61271838262922
    final_loss_median: 32.02421686009695
    normalised_score: 0.513438975540163
    to_target_s: null
