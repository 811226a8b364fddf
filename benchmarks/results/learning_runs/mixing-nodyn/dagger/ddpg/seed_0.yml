task: mixing-nodyn
recipe: dagger
algo: ddpg
seed: 0
steps: 1000
total: 1000
demo_steps: 48000
policy: DDPG set (2x64, relation) + DAgger on planner (240 episodes)
wall_s: 498.00000000000006
source: 'benchmarks/results/learning.md at 3b09794 (run folder not kept: values at the table''s precision, seed 0''s from
  its shipped agent''s score.yml where that is the same setting, wall times the row''s mean)'
curve: null
scores:
  mixing-nodyn-dagger:
    setting: mixing-nodyn-dagger
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: null
    success_rate: 0.95
    final_loss: 10.848315996449486
    final_loss_median: 10.659177459703516
    normalised_score: 0.691970161969967
    to_target_s: null
  mixing-nodyn-dagger-n4:
    setting: mixing-nodyn-dagger-n4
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
    normalised_score: 0.466
    to_target_s: null
  mixing-nodyn-dagger-n20:
    setting: mixing-nodyn-dagger-n20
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
    normalised_score: 0.469
    to_target_s: null
