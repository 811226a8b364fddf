# Pilot and first-attempt runs of the residual recipe (issue 29): periodic evaluations (mean return of the
# run's callback episodes, not held-out ones). The evaluations up to the warm-up's end are the teacher.
- run: first
  task: shaping
  algo: sac
  seed: 2000
  variant: scale 0.25, actor warm-up 5k, no reward normalisation, no cost, no pull, [256, 256] (the first pilot; its folder
    was removed, numbers from the session's log)
  timesteps:
  - 5000
  - 10000
  mean_return:
  - -3275.9
  - -4761.4
- run: v2
  task: shaping
  algo: sac
  seed: 2000
  variant: scale 0.25, residual cost 2, actor warm-up 10k, [256, 256], no pull
  timesteps:
  - 5000
  - 10000
  mean_return:
  - -3275.9
  - -3327.5
- run: v3
  task: shaping
  algo: sac
  seed: 2000
  variant: as v2 with [64, 64]
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  mean_return:
  - -3275.9
  - -3327.5
  - -5354.0
  - -4845.0
- run: v4
  task: shaping
  algo: sac
  seed: 2000
  variant: scale 0.1, residual cost 2, warm-up 10k, [64, 64], no pull
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  - 25000
  mean_return:
  - -3275.9
  - -3327.5
  - -4337.1
  - -4557.3
  - -4592.5
- run: m1
  task: mixing
  algo: sac
  seed: 2000
  variant: as v4 on mixing (arrangement teacher)
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  mean_return:
  - -1915.0
  - -1947.4
  - -2651.7
  - -2603.5
- run: shaping-ddpg-0-pull1
  task: shaping
  algo: ddpg
  seed: 0
  variant: the recipe with DDPG's lr 1e-3 and teacher pull 1 (first attempt; stopped at 25k)
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  - 25000
  mean_return:
  - -3726.9
  - -3581.0
  - -4715.2
  - -5342.4
  - -5801.8
- run: d1
  task: shaping
  algo: ddpg
  seed: 2000
  variant: DDPG, lr 3e-4, teacher pull 10 (stopped at 15k)
  timesteps:
  - 5000
  - 10000
  - 15000
  - 20000
  mean_return:
  - -3275.9
  - -3327.5
  - -3329.4
  - -3334.3
