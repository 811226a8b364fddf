task: position-real
recipe: scratch
algo: ddpg
seed: 0
steps: 150000
total: 150000
demo_steps: 0
policy: DDPG (400-300)
wall_s: 3552.0
source: 'benchmarks/results/learning.md at 3b09794 (run folder not kept: values at the table''s precision, seed 0''s from
  its shipped agent''s score.yml where that is the same setting, wall times the row''s mean)'
curve: null
scores:
  position-real:
    setting: position-real
    steps: 150000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: null
    success_rate: 1.0
    final_loss: 0.0035059158827183572
    final_loss_median: 0.004040932615635173
    normalised_score: null
    to_target_s: 1536.0
