task: shaping-nodyn
recipe: dagger-mlp
algo: sac
seed: 0
steps: 1000
total: 1000
demo_steps: 48000
policy: SAC (2x256) + DAgger on planner (240 episodes)
wall_s: 222.0
source: 'benchmarks/results/learning.md at 3b09794 (run folder not kept: values at the table''s precision, seed 0''s from
  its shipped agent''s score.yml where that is the same setting, wall times the row''s mean)'
curve: null
scores:
  shaping-nodyn-dagger-mlp:
    setting: shaping-nodyn-dagger-mlp
    steps: 1000
    episodes: 20
    first_seed: 1000
    params: {}
    n_objects: null
    success_rate: 0.5
    final_loss: 27.728124753379706
    final_loss_median: 25.643120896725115
    normalised_score: 0.6644670885962349
    to_target_s: null
