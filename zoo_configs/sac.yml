# RL Baselines3 Zoo format (keyed by env id); used by `make train` and by rl_zoo3.train.
# One entry per base env (anchored), then one per catalogue task (MagManTask/<task>-v0, see
# tasks/catalogue.py): `make train TASK=<task>` reads the task's entry (falling back to its base env's),
# and `python -m rl_zoo3.train --env MagManTask/<task>-v0 --gym-packages tasks.catalogue` reads the same.
# A task overrides what differs after the `<<:` merge.
MagMan/Position-v0: &sac-position
  n_timesteps: !!float 1e5
  policy: "MlpPolicy"
  learning_rate: !!float 3e-4
  buffer_size: 300000
  batch_size: 256
  learning_starts: 1000
  gamma: 0.99
  tau: 0.005
  train_freq: 1
  gradient_steps: 1
  policy_kwargs: "dict(net_arch=[256, 256])"

MagMan/CoilForce-v0: &sac-coil
  n_timesteps: !!float 1e5
  policy: "MlpPolicy"
  learning_rate: !!float 3e-4
  buffer_size: 300000
  batch_size: 256
  learning_starts: 1000
  gamma: 0.99
  tau: 0.005
  train_freq: 1
  gradient_steps: 1
  policy_kwargs: "dict(net_arch=[256, 256])"

MagMan/Shaping-v0: &sac-shaping
  n_timesteps: !!float 1e5
  policy: "MlpPolicy"
  learning_rate: !!float 3e-4
  buffer_size: 300000
  batch_size: 256
  learning_starts: 1000
  gamma: 0.99
  tau: 0.005
  train_freq: 1
  gradient_steps: 1
  policy_kwargs: "dict(net_arch=[256, 256])"

MagMan/Mixing-v0: &sac-mixing
  n_timesteps: !!float 1e5
  policy: "MlpPolicy"
  learning_rate: !!float 3e-4
  buffer_size: 300000
  batch_size: 256
  learning_starts: 1000
  gamma: 0.99
  tau: 0.005
  train_freq: 1
  gradient_steps: 1
  policy_kwargs: "dict(net_arch=[256, 256])"

MagMan/Brownian-v0: &sac-brownian
  n_timesteps: !!float 1e5
  policy: "MlpPolicy"
  learning_rate: !!float 3e-4
  buffer_size: 300000
  batch_size: 256
  learning_starts: 1000
  gamma: 0.99
  tau: 0.005
  train_freq: 1
  gradient_steps: 1
  policy_kwargs: "dict(net_arch=[256, 256])"

# The catalogue's tasks.
# Decision (issue 14): the position tasks normalise their
# observations. Positions are metres in 0-0.2 and goals too, so the 5 mm the success needs is 0.005 of an input:
# the unnormalised seed-0 agent (85 % held out) stopped at rest 6-10 mm from its goal, action ~0, in every failure.
MagManTask/position-v0:
  <<: *sac-position
  normalize: "dict(norm_obs=True, norm_reward=False)"
MagManTask/position-precise-v0:
  <<: *sac-position
  normalize: "dict(norm_obs=True, norm_reward=False)"
MagManTask/position-delay-v0:
  <<: *sac-position
  normalize: "dict(norm_obs=True, norm_reward=False)"
  n_timesteps: !!float 1.5e5
MagManTask/position-novel-v0:
  <<: *sac-position
  normalize: "dict(norm_obs=True, norm_reward=False)"
  n_timesteps: !!float 1.5e5
# The real platform's sensing: no velocities, 40 ms delay, 0.7 mm camera noise (issue 14). 150k steps, as
# position-delay and position-novel: position with velocities reached 100 % in its callback evaluations at 25k.
MagManTask/position-real-v0:
  <<: *sac-position
  normalize: "dict(norm_obs=True, norm_reward=False)"
  n_timesteps: !!float 1.5e5
MagManTask/position-2-v0:
  <<: *sac-position
MagManTask/position-5-v0:
  <<: *sac-position
  normalize: "dict(norm_obs=True, norm_reward=False)"
  learning_starts: 2000
  n_timesteps: !!float 3e5
MagManTask/coil-v0:
  <<: *sac-coil
# Every step is a fresh question (position, desired force) independent of the action: a contextual bandit,
# so gamma 0 (the critic learns the reward itself); observations normalised (metres and newtons are tiny).
MagManTask/coil-arena-v0:
  <<: *sac-coil
  gamma: 0.0
  normalize: "dict(norm_obs=True, norm_reward=False)"
# The all-64-coil variant (SAC: 0 % in its evaluations over 57k steps).
MagManTask/coil-arena-full-v0:
  <<: *sac-coil
  gamma: 0.0
  normalize: "dict(norm_obs=True, norm_reward=False)"
MagManTask/shaping-v0:   # issue 13's end-to-end comparison row: reported at 300k steps
  <<: *sac-shaping
  n_timesteps: !!float 3e5
MagManTask/shaping-nodyn-v0:
  <<: *sac-shaping
  n_timesteps: !!float 3e5
MagManTask/shaping-20-nodyn-v0:
  <<: *sac-shaping
  learning_starts: 2000
  n_timesteps: !!float 3e5
MagManTask/shaping-variable-v0:
  <<: *sac-shaping
  learning_starts: 2000
MagManTask/mixing-v0:
  <<: *sac-mixing
MagManTask/mixing-nodyn-v0:
  <<: *sac-mixing
  n_timesteps: !!float 3e5
MagManTask/mixing-20-nodyn-v0:
  <<: *sac-mixing
  learning_starts: 2000
MagManTask/brownian-v0:
  <<: *sac-brownian
# The coverage so far in the observation (issue 13); observations normalised as in the position tasks.
MagManTask/brownian-coverage-v0:
  <<: *sac-brownian
  normalize: "dict(norm_obs=True, norm_reward=False)"
  # Its reward's episode sum is the final metric and SMC, the greedy descent on it, reaches 100 %: a short
  # horizon (0.95: ~20 steps, 0.4 s, the ball's response to a force) is enough.
  gamma: 0.95

# --- Planner hierarchy (issue 13): one env step is one decision (10 control steps through PID + allocator),
# 100 decisions per episode; the observation is the no-dynamics task's, so these also fine-tune its agents.
MagManTask/shaping-hier-v0:
  <<: *sac-shaping
  n_timesteps: !!float 5e4
# Fine-tuning (issue 13): the shipped no-dynamics agent's networks continue on the hierarchy (the zoo's
# --trained-agent; `make train TASK=shaping-hier-ft`). rl_zoo3 does not read `trained_agent`: give it -i.
MagManTask/shaping-hier-ft-v0:
  <<: *sac-shaping
  trained_agent: "benchmarks/agents/shaping-nodyn/sac"
  learning_starts: 200
  # Critic warm-up: the trained actor is held for the first 2000 decisions while the critics learn its value
  # on the dynamics (without it the score fell from the unchanged transfer's 0.721 to 0.648 in 10k decisions).
  actor_warmup: 2000
  n_timesteps: !!float 1e4
MagManTask/shaping-hier-real-v0:
  <<: *sac-shaping
  n_timesteps: !!float 5e4
MagManTask/mixing-hier-v0:
  <<: *sac-mixing
  n_timesteps: !!float 5e4

# --- Object-set policies (issue 12; tasks/set_policy.py): one permutation-equivariant actor and critic for any
# number of objects, trained over a range of counts (VariableObjects) and scored per count with
# `python -m tasks.cli evaluate --agent RUN --n-objects 5,10,15,20`. The ids below are the variable-count tasks
# the issue's targets need; they train once tasks/catalogue.py defines them (see README "Object-set policies").
# On an existing task: `python -m tasks.cli train --task shaping-nodyn --hyperparams policy=SetPolicy`.
# net_arch: the per-object widths (encoder, head and critic alike); normalize and frame_stack are refused.
MagManTask/position-1to5-set-v0:         # 5 slots, 1-5 balls present
  <<: *sac-position
  policy: "SetPolicy"
  policy_kwargs: "dict(net_arch=[64, 64])"
  learning_starts: 2000
  n_timesteps: !!float 3e5
# 10 balls as shaping-nodyn, the set policy against the flat MLP: 50k steps, half the MLP's 100k, which is what
# issue 12's sample-efficiency target asks (the MLP's final score in at most half its steps).
MagManTask/shaping-nodyn-set-v0:
  <<: *sac-shaping
  policy: "SetPolicy"
  policy_kwargs: "dict(net_arch=[64, 64])"
  n_timesteps: !!float 5e4
# The relation pool (issue 12): each ball also pools messages from the others' relative positions.
MagManTask/shaping-nodyn-set-relation-v0:
  <<: *sac-shaping
  policy: "SetPolicy"
  policy_kwargs: "dict(net_arch=[64, 64], pooling='relation')"
  n_timesteps: !!float 5e4
MagManTask/shaping-5to20-nodyn-set-v0:   # 20 slots, 5-20 balls present
  <<: *sac-shaping
  policy: "SetPolicy"
  policy_kwargs: "dict(net_arch=[64, 64])"
  learning_starts: 2000
  n_timesteps: !!float 3e5
MagManTask/shaping-5to15-nodyn-set-v0:   # 15 slots, 5-15 present; scored at 20 with PARAMS="n_objects=20"
  <<: *sac-shaping
  policy: "SetPolicy"
  policy_kwargs: "dict(net_arch=[64, 64])"
  learning_starts: 2000
  n_timesteps: !!float 3e5
MagManTask/mixing-4to20-nodyn-set-v0:    # 20 slots, 4-20 balls present, half of them red
  <<: *sac-mixing
  policy: "SetPolicy"
  policy_kwargs: "dict(net_arch=[64, 64])"
  learning_starts: 2000
  n_timesteps: !!float 3e5

# --- Learned from the gradient planner (tasks/demonstrations.py): the relation set policy's actor trained by
# DAgger on the planner, 12 iterations of 20 episodes (48,000 labelled env steps), then no RL update
# (n_timesteps <= learning_starts): the model saved is the imitation policy, in the algorithm's format.
# rl_zoo3 does not read `demonstrations` (a project key, like actor_warmup): train these with `make train`.
MagManTask/shaping-nodyn-dagger-v0:
  <<: *sac-shaping
  policy: "SetPolicy"
  policy_kwargs: "dict(net_arch=[64, 64], pooling='relation')"
  demonstrations: "dict(expert='planner', iterations=12, episodes=20, grad_steps=3000)"
  learning_starts: 1000
  n_timesteps: 1000
# The architectures compared under the same teacher and budget (issue 12): the flat MLP and mean/max pooling.
MagManTask/shaping-nodyn-dagger-mlp-v0:
  <<: *sac-shaping
  demonstrations: "dict(expert='planner', iterations=12, episodes=20, grad_steps=3000)"
  learning_starts: 1000
  n_timesteps: 1000
MagManTask/shaping-nodyn-dagger-meanmax-v0:
  <<: *sac-shaping
  policy: "SetPolicy"
  policy_kwargs: "dict(net_arch=[64, 64])"
  demonstrations: "dict(expert='planner', iterations=12, episodes=20, grad_steps=3000)"
  learning_starts: 1000
  n_timesteps: 1000
# Position, one policy for 1-5 balls (issue 12), taught by the PID: balls do not interact, so mean/max pooling.
MagManTask/position-1to5-dagger-v0:
  <<: *sac-position
  policy: "SetPolicy"
  policy_kwargs: "dict(net_arch=[64, 64])"
  demonstrations: "dict(expert='pid', iterations=10, episodes=20, grad_steps=3000)"
  learning_starts: 1000
  n_timesteps: 1000
MagManTask/mixing-nodyn-dagger-v0:
  <<: *sac-mixing
  policy: "SetPolicy"
  policy_kwargs: "dict(net_arch=[64, 64], pooling='relation')"
  demonstrations: "dict(expert='planner', iterations=12, episodes=20, grad_steps=3000)"
  learning_starts: 1000
  n_timesteps: 1000
# The same planners taught again through the hierarchy (coils mode with dynamics, planner -> PID -> allocator):
# DAgger from the shipped no-dynamics agent, 6 iterations of 20 episodes (12,000 labelled decisions).
# The relation pool's one-layer messages imitate the mixing planner with a loss of 0.027 (shaping: 0.0024);
# two-layer messages that read both balls (pooling='pairs') fitted it to 0.009 in a pilot (its episodes from
# seed 10 000, judged on seeds 2000-2009, never the held-out 1000-1019).
MagManTask/mixing-nodyn-dagger-pairs-v0:
  <<: *sac-mixing
  policy: "SetPolicy"
  policy_kwargs: "dict(net_arch=[64, 64], pooling='pairs')"
  demonstrations: "dict(expert='planner', iterations=12, episodes=20, grad_steps=3000)"
  learning_starts: 1000
  n_timesteps: 1000
MagManTask/shaping-hier-dagger-v0:
  <<: *sac-shaping
  policy: "SetPolicy"
  policy_kwargs: "dict(net_arch=[64, 64], pooling='relation')"  # the agent's (a fine-tuned run keeps its networks)
  trained_agent: "benchmarks/agents/shaping-nodyn-dagger/sac"
  demonstrations: "dict(expert='planner', iterations=6, episodes=20, grad_steps=2000)"
  learning_starts: 1000
  n_timesteps: 100
MagManTask/mixing-hier-dagger-v0: &sac-mixing-hier-dagger
  <<: *sac-mixing
  policy: "SetPolicy"
  policy_kwargs: "dict(net_arch=[64, 64], pooling='relation')"  # the agent's (a fine-tuned run keeps its networks)
  trained_agent: "benchmarks/agents/mixing-nodyn-dagger/sac"
  demonstrations: "dict(expert='planner', iterations=6, episodes=20, grad_steps=2000)"
  learning_starts: 1000
  n_timesteps: 100
# The same recipe from the pair-message planner (issue 12's architecture for mixing, chosen on pilot seeds).
MagManTask/mixing-hier-dagger-pairs-v0:
  <<: *sac-mixing-hier-dagger
  policy_kwargs: "dict(net_arch=[64, 64], pooling='pairs')"  # the agent's (a fine-tuned run keeps its networks)
  trained_agent: "benchmarks/agents/mixing-nodyn-dagger-pairs/sac"
# One DAgger policy over a range of counts (issue 12). With 20 slots a sample holds up to 4 x the 10-ball
# pairs, so the regression batch is 128 (the Adam steps then cost about what the 10-ball runs' do).
MagManTask/shaping-nodyn-dagger-half-v0:   # issue 12's sample efficiency: half the flat MLP's labelled steps
  <<: *sac-shaping
  policy: "SetPolicy"
  policy_kwargs: "dict(net_arch=[64, 64], pooling='relation')"
  demonstrations: "dict(expert='planner', iterations=6, episodes=20, grad_steps=3000)"
  learning_starts: 1000
  n_timesteps: 1000
MagManTask/shaping-5to20-nodyn-dagger-v0:
  <<: *sac-shaping
  policy: "SetPolicy"
  policy_kwargs: "dict(net_arch=[64, 64], pooling='relation')"
  demonstrations: "dict(expert='planner', iterations=12, episodes=20, grad_steps=3000, batch_size=128)"
  learning_starts: 1000
  n_timesteps: 1000
MagManTask/shaping-5to15-nodyn-dagger-v0:
  <<: *sac-shaping
  policy: "SetPolicy"
  policy_kwargs: "dict(net_arch=[64, 64], pooling='relation')"
  demonstrations: "dict(expert='planner', iterations=12, episodes=20, grad_steps=3000, batch_size=128)"
  learning_starts: 1000
  n_timesteps: 1000
MagManTask/mixing-4to20-nodyn-dagger-v0:
  <<: *sac-mixing
  policy: "SetPolicy"
  policy_kwargs: "dict(net_arch=[64, 64], pooling='pairs')"
  demonstrations: "dict(expert='planner', iterations=12, episodes=20, grad_steps=3000, batch_size=128)"
  learning_starts: 1000
  n_timesteps: 1000
