task: shaping-nodyn
recipe: dagger-half
algo: sac
seed: 0
steps: 1000
total: 1000
demo_steps: 24000
policy: SAC set (2x64, relation) + DAgger on planner (120 episodes)
wall_s: 270.0
source: 'benchmarks/results/learning.md at 3b09794 (run folder not kept: values at the table''s precision, seed 0''s from
  its shipped agent''s score.yml where that is the same setting, wall times the row''s mean)'
curve: null
scores:
  shaping-nodyn-dagger-half:
    setting: shaping-nodyn-dagger-half
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: null
    success_rate: 1.0
    final_loss: 12.052719690090898
    final_loss_median: 11.515352120519399
    normalised_score: 0.9317657421176057
    to_target_s: null
