task: shaping-5to15-nodyn
recipe: dagger
algo: sac
seed: 1
steps: 1000
total: 1000
demo_steps: 48000
policy: SAC set (2x64, relation) + DAgger on planner (240 episodes)
wall_s: 744.0
source: 'benchmarks/results/learning.md at 3b09794 (run folder not kept: values at the table''s precision, seed 0''s from
  its shipped agent''s score.yml where that is the same setting, wall times the row''s mean)'
curve: null
scores:
  shaping-5to15-nodyn-dagger-n20:
    setting: shaping-5to15-nodyn-dagger-n20
    steps: 1000
    episodes: 20
    first_seed: 1000
    params:
      n_objects: 20
    n_objects: null
    success_rate: null
    final_loss: null
    final_loss_median: null
    normalised_score: 0.915
    to_target_s: null
