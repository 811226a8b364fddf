study: residual-parts
variant: all-three
seed: 2000
task: mixing-nodyn
recipe: residual
algo: ddpg
hyperparameters:
  replay_buffer_class: tasks.policies.teacher_buffer.TeacherMixReplayBuffer
  replay_buffer_kwargs: dict(demo_transitions=10000, demo_fraction=0.25)
  policy_kwargs: dict(net_arch=[64, 64], teacher_pull=10.0, critic_layer_norm=True)
  callback:
  - tasks.training.callbacks.ActorWarmup:
      steps: 10000
  - tasks.training.callbacks.TeacherPullDecay:
      start: 10000
      steps: 10000
steps: 30000
wall_s: 327.0
episodes: 20 (pilot seeds 2000-2019)
score: 0.8717
reference: teacher arrangement
reference_score: 0.8731
final_ent_coef: null
curve:
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  - 25000
  - 30000
  mean_score:
  - 0.8691
  - 0.8691
  - 0.8692
  - 0.8675
  - 0.8695
  - 0.8694
