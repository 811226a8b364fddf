# Pilots (seeds 2000+, never held out) against the dip after the residual actor's release on shaping-hier-real,
# DDPG, 20 callback episodes: periodic normalised score minus the teacher's on the same episodes.
# Written from the pilot runs' evaluations.npz (scripts outside the repository calling tasks.training.train.train_to
# with the recipe and hyper_overrides for the variant).
- run: base2000
  task: shaping-hier-real
  algo: ddpg
  seed: 2000
  variant: the recipe (teacher pull 10, released at once)
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  minus_teacher:
  - 0.0
  - 0.0
  - 0.0289
  - 0.0318
  teacher: 0.9623
  wall_s: 601.8
- run: base2001
  task: shaping-hier-real
  algo: ddpg
  seed: 2001
  variant: the recipe (teacher pull 10, released at once)
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  minus_teacher:
  - -0.0
  - -0.0
  - 0.0111
  - 0.0354
  teacher: 0.9624
  wall_s: 503.8
- run: pull2000
  task: shaping-hier-real
  algo: ddpg
  seed: 2000
  variant: teacher pull 30
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  minus_teacher:
  - 0.0
  - 0.0
  - 0.0179
  - 0.035
  teacher: 0.9623
  wall_s: 603.6
- run: pull2001
  task: shaping-hier-real
  algo: ddpg
  seed: 2001
  variant: teacher pull 30
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  minus_teacher:
  - -0.0
  - -0.0
  - 0.0292
  - 0.0218
  teacher: 0.9624
  wall_s: 502.6
- run: base2018
  task: shaping-hier-real
  algo: ddpg
  seed: 2018
  variant: the recipe (teacher pull 10, released at once)
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  minus_teacher:
  - 0.0
  - 0.0
  - 0.001
  - -0.0059
  teacher: 0.9935
  wall_s: 626.6
- run: base2042
  task: shaping-hier-real
  algo: ddpg
  seed: 2042
  variant: the recipe (teacher pull 10, released at once)
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  minus_teacher:
  - 0.0
  - 0.0
  - -0.0051
  - -0.0045
  teacher: 0.9943
  wall_s: 618.3
- run: pull2018
  task: shaping-hier-real
  algo: ddpg
  seed: 2018
  variant: teacher pull 30
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  minus_teacher:
  - 0.0
  - 0.0
  - -0.0003
  - -0.0055
  teacher: 0.9935
  wall_s: 531.2
- run: pull2042
  task: shaping-hier-real
  algo: ddpg
  seed: 2042
  variant: teacher pull 30
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  minus_teacher:
  - 0.0
  - 0.0
  - -0.005
  - -0.0038
  teacher: 0.9943
  wall_s: 524.0
- run: ramp2018
  task: shaping-hier-real
  algo: ddpg
  seed: 2018
  variant: 'slow release: the actor''s learning rate ramped up over 10k steps'
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  minus_teacher:
  - 0.0
  - 0.0
  - -0.0109
  - -0.0108
  teacher: 0.9935
  wall_s: 548.9
- run: ramp2042
  task: shaping-hier-real
  algo: ddpg
  seed: 2042
  variant: 'slow release: the actor''s learning rate ramped up over 10k steps'
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  minus_teacher:
  - 0.0
  - 0.0
  - -0.0076
  - -0.0025
  teacher: 0.9943
  wall_s: 544.4
