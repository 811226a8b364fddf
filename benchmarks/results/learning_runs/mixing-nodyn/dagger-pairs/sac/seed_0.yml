task: mixing-nodyn
recipe: dagger-pairs
algo: sac
seed: 0
steps: 1000
total: 1000
demo_steps: 48000
policy: SAC set (2x64, pairs) + DAgger on planner (240 episodes)
wall_s: 1854.0
source: 'benchmarks/results/learning.md at 3b09794 (run folder not kept: values at the table''s precision, seed 0''s from
  its shipped agent''s score.yml where that is the same setting, wall times the row''s mean)'
curve: null
scores:
  mixing-nodyn-dagger-pairs:
    setting: mixing-nodyn-dagger-pairs
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: null
    success_rate: 1.0
    final_loss: 10.06810408587896
    final_loss_median: 9.976761299938282
    normalised_score: 0.7405789724656369
    to_target_s: null
  mixing-nodyn-dagger-pairs-n4:
    setting: mixing-nodyn-dagger-pairs-n4
    steps: 1000
    episodes: 20
    first_seed: 1000
    params:
      n_red: 2
      n_blue: 2
    n_objects: null
    success_rate: null
    final_loss: null
    final_loss_median: null
    normalised_score: 0.622
    to_target_s: null
  mixing-nodyn-dagger-pairs-n20:
    setting: mixing-nodyn-dagger-pairs-n20
    steps: 1000
    episodes: 20
    first_seed: 1000
    params:
      n_red: 10
      n_blue: 10
    n_objects: null
    success_rate: null
    final_loss: null
    final_loss_median: null
    normalised_score: 0.733
    to_target_s: null
