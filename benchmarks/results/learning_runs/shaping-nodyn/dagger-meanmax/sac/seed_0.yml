task: shaping-nodyn
recipe: dagger-meanmax
algo: sac
seed: 0
steps: 1000
total: 1000
demo_steps: 48000
policy: SAC set (2x64) + DAgger on planner (240 episodes)
wall_s: 444.0
source: 'benchmarks/results/learning.md at 3b09794 (run folder not kept: values at the table''s precision, seed 0''s from
  its shipped agent''s score.yml where that is the same setting, wall times the row''s mean)'
curve: null
scores:
  shaping-nodyn-dagger-meanmax:
    setting: shaping-nodyn-dagger-meanmax
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: null
    success_rate: 1.0
    final_loss: 13.084534754830901
    final_loss_median: 12.790427702081914
    normalised_score: 0.9147167494742646
    to_target_s: null
