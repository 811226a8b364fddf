task: position-delay
recipe: scratch
algo: ddpg
seed: 0
steps: 150000
total: 150000
demo_steps: 0
policy: DDPG (400-300)
wall_s: 3594.0
source: 'benchmarks/results/learning.md at 3b09794 (run folder not kept: values at the table''s precision, seed 0''s from
  its shipped agent''s score.yml where that is the same setting, wall times the row''s mean)'
curve: null
scores:
  position-delay:
    setting: position-delay
    steps: 150000
    episodes: 20
    first_seed: 1000
    params:
      position_error_std: 0.0007
    n_objects: null
    success_rate: 1.0
    final_loss: 0.002121664217696991
    final_loss_median: 0.001945579458285357
    normalised_score: null
    to_target_s: 1326.0
