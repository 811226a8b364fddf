task: mixing-hier
recipe: dagger
algo: sac
seed: 1
steps: 100
total: 100
demo_steps: 12000
policy: SAC set (2x64, relation) + DAgger on planner (120 episodes)
wall_s: 744.0
source: 'benchmarks/results/learning.md at 3b09794 (run folder not kept: values at the table''s precision, seed 0''s from
  its shipped agent''s score.yml where that is the same setting, wall times the row''s mean)'
curve: null
scores:
  mixing-hier-dagger:
    setting: mixing-hier-dagger
    steps: 100
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: null
    success_rate: null
    final_loss: null
    final_loss_median: null
    normalised_score: 0.645
    to_target_s: null
