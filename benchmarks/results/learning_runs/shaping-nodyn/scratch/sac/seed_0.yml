task: shaping-nodyn
recipe: scratch
algo: sac
seed: 0
steps: 100000
total: 100000
demo_steps: 0
policy: SAC (2x256)
wall_s: 4032.0000000000005
source: 'benchmarks/results/learning.md at 3b09794 (run folder not kept: values at the table''s precision, seed 0''s from
  its shipped agent''s score.yml where that is the same setting, wall times the row''s mean)'
curve: null
scores:
  shaping-nodyn:
    setting: shaping-nodyn
    steps: 100000
    episodes: 20
    first_seed: 1000
    params: {}
    success_rate: 0.95
    final_loss: 22.66412081143778
    final_loss_median: 21.692381756579557
    normalised_score: 0.7528687258054417
    to_target_s: null
