task: mixing-nodyn
recipe: scratch
algo: sac
seed: 0
steps: 100000
total: 100000
demo_steps: 0
policy: SAC (2x256)
wall_s: 2280.0
source: 'benchmarks/results/learning.md at 3b09794 (run folder not kept: values at the table''s precision, seed 0''s from
  its shipped agent''s score.yml where that is the same setting, wall times the row''s mean)'
curve: null
scores:
  mixing-nodyn:
    setting: mixing-nodyn
    steps: 100000
    episodes: 20
    first_seed: 1000
    params: {}
    success_rate: 1.0
    final_loss: 9.750498809822256
    final_loss_median: 9.750498809822254
    normalised_score: 0.7603626195019227
    to_target_s: null
