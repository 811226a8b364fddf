task: shaping-nodyn
recipe: dagger
algo: sac
seed: 0
steps: 1000
total: 1000
demo_steps: 48000
policy: SAC set (2x64, relation) + DAgger on planner (240 episodes)
wall_s: 1068.0
source: 'benchmarks/results/learning.md at 3b09794 (run folder not kept: values at the table''s precision, seed 0''s from
  its shipped agent''s score.yml where that is the same setting, wall times the row''s mean)'
curve: null
scores:
  shaping-nodyn-dagger:
    setting: shaping-nodyn-dagger
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    success_rate: 1.0
    final_loss: 12.090288654429342
    final_loss_median: 11.374506934613933
    normalised_score: 0.9319460400931738
    to_target_s: null
  shaping-nodyn-dagger-n5:
    setting: shaping-nodyn-dagger-n5
    steps: 1000
    episodes: 20
    first_seed: 1000
    params:
      n_objects: 5
    n_objects: null
    success_rate: null
    final_loss: null
    final_loss_median: null
    normalised_score: 0.882
    to_target_s: null
  shaping-nodyn-dagger-n15:
    setting: shaping-nodyn-dagger-n15
    steps: 1000
    episodes: 20
    first_seed: 1000
    params:
      n_objects: 15
    n_objects: null
    success_rate: null
    final_loss: null
    final_loss_median: null
    normalised_score: 0.92
    to_target_s: null
  shaping-nodyn-dagger-n20:
    setting: shaping-nodyn-dagger-n20
    steps: 1000
    episodes: 20
    first_seed: 1000
    params:
      n_objects: 20
    n_objects: null
    success_rate: null
    final_loss: null
    final_loss_median: null
    normalised_score: 0.89
    to_target_s: null
