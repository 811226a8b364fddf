task: shaping-hier
recipe: dagger
algo: sac
seed: 0
steps: 100
total: 100
demo_steps: 12000
policy: SAC set (2x64, relation) + DAgger on planner (120 episodes)
wall_s: 432.0
source: 'benchmarks/results/learning.md at 3b09794 (run folder not kept: values at the table''s precision, seed 0''s from
  its shipped agent''s score.yml where that is the same setting, wall times the row''s mean)'
curve: null
scores:
  shaping-hier-dagger:
    setting: shaping-hier-dagger
    steps: 100
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: null
    success_rate: 1.0
    final_loss: 12.956115520408904
    final_loss_median: 12.589760850248554
    normalised_score: 0.9168858257283873
    to_target_s: null
