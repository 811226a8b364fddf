shaping-hier-real-ddpg-2018:
  episodes: 200
  play_rate:
    decisions: 500
    mean_abs_residual: 0.00414
    median_gap: 0.00076
    passed: 0.944
  same: true
shaping-hier-real-ddpg-2042:
  episodes: 200
  play_rate:
    decisions: 500
    mean_abs_residual: 0.00535
    median_gap: 0.000428
    passed: 0.818
  same: true
