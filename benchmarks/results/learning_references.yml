position|position|{}|20|1000:
  policy: pid
  success_rate: 1.0
  final_loss_median: 0.0023
  normalised_score: null
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
position-precise|position|{}|20|1000:
  policy: pid
  success_rate: 1.0
  final_loss_median: 0.0023
  normalised_score: null
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
'position-delay|position|{"delay": 2, "position_error_std": 0.0007}|20|1000':
  policy: pid
  success_rate: 1.0
  final_loss_median: null
  normalised_score: null
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
'position-novel|position|{"share_velocity": false}|20|1000':
  policy: pid
  success_rate: 1.0
  final_loss_median: null
  normalised_score: null
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
'position-real|position|{"delay": 2, "position_error_std": 0.0007, "share_velocity": false}|20|1000':
  policy: pid
  success_rate: 1.0
  final_loss_median: null
  normalised_score: null
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
coil-arena|coil-arena|{}|20|1000:
  policy: allocator
  success_rate: null
  final_loss_median: 0.0002
  normalised_score: null
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
shaping-nodyn|shaping-nodyn|{}|20|1000:
  policy: gradient
  success_rate: null
  final_loss_median: null
  normalised_score: 0.98
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
shaping-nodyn-set|shaping-nodyn|{}|20|1000:
  policy: gradient
  success_rate: null
  final_loss_median: null
  normalised_score: 0.98
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
shaping-nodyn-dagger|shaping-nodyn|{}|20|1000:
  policy: gradient
  success_rate: null
  final_loss_median: null
  normalised_score: 0.98
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
shaping-nodyn-dagger-mlp|shaping-nodyn|{}|20|1000:
  policy: gradient
  success_rate: null
  final_loss_median: null
  normalised_score: 0.98
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
shaping-nodyn-dagger-meanmax|shaping-nodyn|{}|20|1000:
  policy: gradient
  success_rate: null
  final_loss_median: null
  normalised_score: 0.98
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
'position-1to5-dagger-n1|position|{"n_objects": 1}|20|1000':
  policy: pid
  success_rate: 1.0
  final_loss_median: null
  normalised_score: null
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
'position-1to5-dagger-n2|position|{"n_objects": 2}|20|1000':
  policy: pid
  success_rate: 1.0
  final_loss_median: null
  normalised_score: null
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
'position-1to5-dagger-n3|position|{"n_objects": 3}|20|1000':
  policy: pid
  success_rate: 1.0
  final_loss_median: null
  normalised_score: null
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
'position-1to5-dagger-n4|position|{"n_objects": 4}|20|1000':
  policy: pid
  success_rate: 1.0
  final_loss_median: null
  normalised_score: null
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
'position-1to5-dagger-n5|position|{"n_objects": 5}|20|1000':
  policy: pid
  success_rate: 1.0
  final_loss_median: null
  normalised_score: null
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
'shaping-nodyn-dagger-n5|shaping-nodyn|{"n_objects": 5}|20|1000':
  policy: gradient
  success_rate: null
  final_loss_median: null
  normalised_score: 0.975
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
'shaping-nodyn-dagger-n15|shaping-nodyn|{"n_objects": 15}|20|1000':
  policy: gradient
  success_rate: null
  final_loss_median: null
  normalised_score: 0.981
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
'shaping-nodyn-dagger-n20|shaping-nodyn|{"n_objects": 20}|20|1000':
  policy: gradient
  success_rate: null
  final_loss_median: null
  normalised_score: 0.978
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
shaping-nodyn-dagger-half|shaping-nodyn|{}|20|1000:
  policy: gradient
  success_rate: null
  final_loss_median: null
  normalised_score: 0.98
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
'shaping-5to20-nodyn-dagger-n5|shaping-nodyn|{"n_objects": 5}|20|1000':
  policy: gradient
  success_rate: null
  final_loss_median: null
  normalised_score: 0.975
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
'shaping-5to20-nodyn-dagger-n10|shaping-nodyn|{"n_objects": 10}|20|1000':
  policy: gradient
  success_rate: null
  final_loss_median: null
  normalised_score: 0.98
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
'shaping-5to20-nodyn-dagger-n15|shaping-nodyn|{"n_objects": 15}|20|1000':
  policy: gradient
  success_rate: null
  final_loss_median: null
  normalised_score: 0.981
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
'shaping-5to20-nodyn-dagger-n20|shaping-nodyn|{"n_objects": 20}|20|1000':
  policy: gradient
  success_rate: null
  final_loss_median: null
  normalised_score: 0.978
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
'shaping-5to15-nodyn-dagger-n20|shaping-nodyn|{"n_objects": 20}|20|1000':
  policy: gradient
  success_rate: null
  final_loss_median: null
  normalised_score: 0.978
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
'mixing-4to20-nodyn-dagger-n4|mixing-nodyn|{"n_blue": 2, "n_red": 2}|20|1000':
  policy: gradient
  success_rate: null
  final_loss_median: null
  normalised_score: 0.851
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
'mixing-4to20-nodyn-dagger-n6|mixing-nodyn|{"n_blue": 3, "n_red": 3}|20|1000':
  policy: gradient
  success_rate: null
  final_loss_median: null
  normalised_score: 0.828
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
'mixing-4to20-nodyn-dagger-n8|mixing-nodyn|{"n_blue": 4, "n_red": 4}|20|1000':
  policy: gradient
  success_rate: null
  final_loss_median: null
  normalised_score: 0.842
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
'mixing-4to20-nodyn-dagger-n10|mixing-nodyn|{"n_blue": 5, "n_red": 5}|20|1000':
  policy: gradient
  success_rate: null
  final_loss_median: null
  normalised_score: 0.815
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
'mixing-4to20-nodyn-dagger-n12|mixing-nodyn|{"n_blue": 6, "n_red": 6}|20|1000':
  policy: gradient
  success_rate: null
  final_loss_median: null
  normalised_score: 0.828
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
'mixing-4to20-nodyn-dagger-n14|mixing-nodyn|{"n_blue": 7, "n_red": 7}|20|1000':
  policy: gradient
  success_rate: null
  final_loss_median: null
  normalised_score: 0.789
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
'mixing-4to20-nodyn-dagger-n16|mixing-nodyn|{"n_blue": 8, "n_red": 8}|20|1000':
  policy: gradient
  success_rate: null
  final_loss_median: null
  normalised_score: 0.794
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
'mixing-4to20-nodyn-dagger-n18|mixing-nodyn|{"n_blue": 9, "n_red": 9}|20|1000':
  policy: gradient
  success_rate: null
  final_loss_median: null
  normalised_score: 0.792
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
'mixing-4to20-nodyn-dagger-n20|mixing-nodyn|{"n_blue": 10, "n_red": 10}|20|1000':
  policy: gradient
  success_rate: null
  final_loss_median: null
  normalised_score: 0.794
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
shaping|shaping|{}|20|1000:
  policy: gradient
  success_rate: null
  final_loss_median: null
  normalised_score: 0.978
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
shaping-hier-ft|shaping-hier-mean|{}|20|1000:
  policy: planner
  success_rate: null
  final_loss_median: null
  normalised_score: 0.923
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
shaping-hier-dagger|shaping-hier|{}|20|1000:
  policy: planner
  success_rate: null
  final_loss_median: null
  normalised_score: 0.923
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
mixing-hier-dagger|mixing-hier|{}|20|1000:
  policy: planner
  success_rate: null
  final_loss_median: null
  normalised_score: 0.699
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
mixing-hier-dagger-pairs|mixing-hier|{}|20|1000:
  policy: planner
  success_rate: null
  final_loss_median: null
  normalised_score: 0.699
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
mixing-nodyn|mixing-nodyn|{}|20|1000:
  policy: gradient
  success_rate: null
  final_loss_median: null
  normalised_score: 0.815
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
mixing-nodyn-dagger|mixing-nodyn|{}|20|1000:
  policy: gradient
  success_rate: null
  final_loss_median: null
  normalised_score: 0.815
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
mixing-nodyn-dagger-pairs|mixing-nodyn|{}|20|1000:
  policy: gradient
  success_rate: null
  final_loss_median: null
  normalised_score: 0.815
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
'mixing-nodyn-dagger-n4|mixing-nodyn|{"n_blue": 2, "n_red": 2}|20|1000':
  policy: gradient
  success_rate: null
  final_loss_median: null
  normalised_score: 0.851
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
'mixing-nodyn-dagger-n20|mixing-nodyn|{"n_blue": 10, "n_red": 10}|20|1000':
  policy: gradient
  success_rate: null
  final_loss_median: null
  normalised_score: 0.794
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
'mixing-nodyn-dagger-pairs-n4|mixing-nodyn|{"n_blue": 2, "n_red": 2}|20|1000':
  policy: gradient
  success_rate: null
  final_loss_median: null
  normalised_score: 0.851
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
'mixing-nodyn-dagger-pairs-n20|mixing-nodyn|{"n_blue": 10, "n_red": 10}|20|1000':
  policy: gradient
  success_rate: null
  final_loss_median: null
  normalised_score: 0.794
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
brownian-coverage|brownian-coverage|{}|20|1000:
  policy: smc
  success_rate: 1.0
  final_loss_median: null
  normalised_score: null
  source: benchmarks/results/learning.md at 3b09794 (the table's precision)
position-5|position-5|{}|20|1000:
  policy: pid
  success_rate: 1.0
  final_loss_median: 0.0008318677843954204
  normalised_score: null
shaping-nodyn-set-relation|shaping-nodyn|{}|20|1000:
  policy: gradient
  success_rate: 1.0
  final_loss_median: 9.010074331533206
  normalised_score: 0.9795140010050002
shaping-20-nodyn|shaping-20-nodyn|{}|20|1000:
  policy: gradient
  success_rate: 1.0
  final_loss_median: 8.5436546159217
  normalised_score: 0.9781314323308943
position-her-fast|position|{}|20|1000:
  policy: pid
  success_rate: 1.0
  final_loss_median: 0.002284851938680544
  normalised_score: null
