# The learning benchmark's matrix (issue 28): every row is a task (what is solved, tasks/catalogue/tasks.py) learned
# with a recipe (how, tasks/catalogue/recipes.py), trained with each of its algorithms over its seeds, and scored by the
# evaluation harness on held-out episodes (seeds 1000-1019). `make learn` trains what is not recorded yet;
# `make learn REPORT=1` (--report-only) writes benchmarks/results/learning.md (the summary) and one page per task
# under benchmarks/results/learning/.
#
# A row:
#   name        the key its scores are recorded under (records' `scores`, learning_references.yml): unique;
#               the rows that existed before issue 28 keep their old setting names so the committed records
#               feed them unchanged
#   task        a catalogue task;  recipe: a recipe (scratch, residual, dagger, ...)
#   label       one line: what the row measures
#   target      kind: success (success rate >= threshold) | force (median relative force error <= threshold)
#               | score (normalised score >= threshold); every_seed: the worst seed must meet it;
#               max_median_error: also the median final distance (m) at most this
#   thesis      what the thesis (the seed) reported for it
#   algos, seeds  default: `defaults` below (seeds 0 .. seeds-1)
#   eval_params the scoring episodes' env parameters (training uses the task's own)
#   n_objects   every scoring episode has exactly this many objects
#   reference   {task, params}: the classical controller scored on the same episodes (default: the row's own)
#   variant     true: a row scored at other parameters than the task's own (a count, a noise); the summary
#               shows each (task, recipe)'s first non-variant row, the task's page every row
#   records     residual: its runs are benchmarks/residual.py's (benchmarks/results/residual_runs/), read as
#               they are; the scheduler leaves them to that script
defaults: {algos: [sac, ddpg], seeds: 3}
rows:
  - name: position
    task: position
    recipe: scratch
    algos: [sac, ddpg, tqc, crossq]  # issue 31: sb3-contrib's TQC and CrossQ against SAC
    label: position, 1 ball, velocities
    target: {kind: success, threshold: 0.95, max_median_error: 0.002}
    thesis: learned
  - name: position-her-fast
    task: position
    recipe: her-fast
    algos: [sac, ddpg, tqc]  # issue 31; no CrossQ: sb3-contrib's has no MultiInputPolicy for HER's dict observations
    label: position, 1 ball, velocities, HER with 2x64 networks, stopped at the first evaluation meeting the target
    target: {kind: success, threshold: 0.95, max_median_error: 0.002}
    thesis: learned
  - name: position-precise
    task: position-precise
    recipe: scratch
    label: position, 1 ball, velocities, finish bonus graded by closeness
    target: {kind: success, threshold: 0.95, max_median_error: 0.002}
    thesis: learned
    reference:
      task: position
      params: {}
  - name: position-delay
    task: position-delay
    recipe: scratch
    label: position, 40 ms delay, evaluated with 0.7 mm noise
    target: {kind: success, threshold: 0.9}
    thesis: learned (no noise)
    eval_params: {position_error_std: 0.0007}
    reference:
      task: position
      params: {delay: 2, position_error_std: 0.0007}
  - name: position-novel
    task: position-novel
    recipe: scratch
    label: position without velocities (past frames and actions)
    target: {kind: success, threshold: 0.95, every_seed: true}
    thesis: failed
    reference:
      task: position
      params: {share_velocity: false}
  - name: position-real
    task: position-real
    recipe: scratch
    label: 'position as the real platform senses it: no velocities, 40 ms delay, 0.7 mm noise'
    target: {kind: success, threshold: 0.9}
    thesis: never tried
    reference:
      task: position
      params: {share_velocity: false, delay: 2, position_error_std: 0.0007}
  - name: position-5
    task: position-5
    recipe: scratch
    label: position, 5 balls
    target: {kind: success, threshold: 0.9}
    thesis: '"significantly greater challenge"'
  - name: coil-arena
    task: coil-arena
    recipe: scratch
    algos: [sac, ddpg, tqc, crossq]  # issue 31: sb3-contrib's TQC and CrossQ against SAC
    label: coil control over the whole 8 x 8 arena (the 2 x 2 coils around the ball)
    target: {kind: force, threshold: 0.1}
    thesis: failed (centre only)
  - name: shaping-nodyn
    task: shaping-nodyn
    recipe: scratch
    algos: [sac, ddpg, tqc, crossq]  # issue 31: sb3-contrib's TQC and CrossQ against SAC
    label: shaping, 10 balls, no dynamics
    target: {kind: score, threshold: 0.9}
    thesis: learned
  - name: shaping-nodyn-set
    task: shaping-nodyn
    recipe: set
    label: 'shaping, 10 balls, no dynamics, object-set policy (issue 12: the MLP''s final score in half its steps)'
    target: {kind: score, threshold: 0.9}
    thesis: learned (flat MLP)
  - name: shaping-nodyn-set-relation
    task: shaping-nodyn
    recipe: set-relation
    label: shaping, 10 balls, no dynamics, object-set policy with the relation pool (issue 12)
    target: {kind: score, threshold: 0.9}
    thesis: learned (flat MLP)
  - name: shaping-nodyn-dagger
    task: shaping-nodyn
    recipe: dagger
    label: shaping, 10 balls, no dynamics, learned from the gradient planner (DAgger; no RL update)
    target: {kind: score, threshold: 0.9}
    thesis: learned (RL)
  - name: shaping-nodyn-dagger-mlp
    task: shaping-nodyn
    recipe: dagger-mlp
    label: 'shaping, 10 balls, no dynamics, DAgger on the gradient planner: the flat MLP (issue 12''s architecture comparison)'
    target: {kind: score, threshold: 0.9}
    thesis: learned (RL)
  - name: shaping-nodyn-dagger-meanmax
    task: shaping-nodyn
    recipe: dagger-meanmax
    label: 'shaping, 10 balls, no dynamics, DAgger on the gradient planner: the mean/max set policy (issue 12''s architecture
      comparison)'
    target: {kind: score, threshold: 0.9}
    thesis: learned (RL)
  - name: position-1to5-dagger-n1
    variant: true
    task: position-1to5
    recipe: dagger-meanmax
    label: position, 1 of 5 balls present, one policy for 1-5 balls taught by DAgger on the PID (issue 12; at 5 also issue
      14's position-5)
    target: {kind: success, threshold: 0.9}
    thesis: '-'
    n_objects: 1
    reference:
      task: position
      params: {n_objects: 1}
  - name: position-1to5-dagger-n2
    variant: true
    task: position-1to5
    recipe: dagger-meanmax
    label: position, 2 of 5 balls present, one policy for 1-5 balls taught by DAgger on the PID (issue 12; at 5 also issue
      14's position-5)
    target: {kind: success, threshold: 0.9}
    thesis: '-'
    n_objects: 2
    reference:
      task: position
      params: {n_objects: 2}
  - name: position-1to5-dagger-n3
    variant: true
    task: position-1to5
    recipe: dagger-meanmax
    label: position, 3 of 5 balls present, one policy for 1-5 balls taught by DAgger on the PID (issue 12; at 5 also issue
      14's position-5)
    target: {kind: success, threshold: 0.9}
    thesis: '-'
    n_objects: 3
    reference:
      task: position
      params: {n_objects: 3}
  - name: position-1to5-dagger-n4
    variant: true
    task: position-1to5
    recipe: dagger-meanmax
    label: position, 4 of 5 balls present, one policy for 1-5 balls taught by DAgger on the PID (issue 12; at 5 also issue
      14's position-5)
    target: {kind: success, threshold: 0.9}
    thesis: '-'
    n_objects: 4
    reference:
      task: position
      params: {n_objects: 4}
  - name: position-1to5-dagger-n5
    task: position-1to5
    recipe: dagger-meanmax
    label: position, 5 of 5 balls present, one policy for 1-5 balls taught by DAgger on the PID (issue 12; at 5 also issue
      14's position-5)
    target: {kind: success, threshold: 0.9}
    thesis: '"significantly greater challenge"'
    n_objects: 5
    reference:
      task: position
      params: {n_objects: 5}
  - name: shaping-nodyn-dagger-n5
    variant: true
    task: shaping-nodyn
    recipe: dagger
    label: 'shaping, 5 balls, no dynamics: the 10-ball DAgger policy unchanged (issue 12: one policy, >= 0.8 at every count)'
    target: {kind: score, threshold: 0.8}
    thesis: failed for N != 10
    eval_params: {n_objects: 5}
    reference:
      task: shaping-nodyn
      params: {n_objects: 5}
  - name: shaping-nodyn-dagger-n15
    variant: true
    task: shaping-nodyn
    recipe: dagger
    label: 'shaping, 15 balls, no dynamics: the 10-ball DAgger policy unchanged (issue 12: one policy, >= 0.8 at every
      count)'
    target: {kind: score, threshold: 0.8}
    thesis: failed for N != 10
    eval_params: {n_objects: 15}
    reference:
      task: shaping-nodyn
      params: {n_objects: 15}
  - name: shaping-nodyn-dagger-n20
    variant: true
    task: shaping-nodyn
    recipe: dagger
    label: 'shaping, 20 balls, no dynamics: the 10-ball DAgger policy unchanged (issue 12: one policy, >= 0.8 at every
      count)'
    target: {kind: score, threshold: 0.8}
    thesis: failed for N != 10
    eval_params: {n_objects: 20}
    reference:
      task: shaping-nodyn
      params: {n_objects: 20}
  - name: shaping-nodyn-dagger-half
    task: shaping-nodyn
    recipe: dagger-half
    label: 'shaping, 10 balls, no dynamics, the relation set policy with half the DAgger budget (issue 12''s sample efficiency:
      the flat MLP''s shaping-nodyn-dagger-mlp score with 48,000 labelled steps)'
    target: {kind: score, threshold: 0.9}
    thesis: learned (RL)
  - name: shaping-5to20-nodyn-dagger-n5
    variant: true
    task: shaping-5to20-nodyn
    recipe: dagger
    label: shaping, 5 of 20 balls present, no dynamics, one policy taught by DAgger over 5-20 balls (issue 12)
    target: {kind: score, threshold: 0.8}
    thesis: failed for N != 10
    n_objects: 5
    reference:
      task: shaping-nodyn
      params: {n_objects: 5}
  - name: shaping-5to20-nodyn-dagger-n10
    variant: true
    task: shaping-5to20-nodyn
    recipe: dagger
    label: shaping, 10 of 20 balls present, no dynamics, one policy taught by DAgger over 5-20 balls (issue 12)
    target: {kind: score, threshold: 0.8}
    thesis: failed for N != 10
    n_objects: 10
    reference:
      task: shaping-nodyn
      params: {n_objects: 10}
  - name: shaping-5to20-nodyn-dagger-n15
    variant: true
    task: shaping-5to20-nodyn
    recipe: dagger
    label: shaping, 15 of 20 balls present, no dynamics, one policy taught by DAgger over 5-20 balls (issue 12)
    target: {kind: score, threshold: 0.8}
    thesis: failed for N != 10
    n_objects: 15
    reference:
      task: shaping-nodyn
      params: {n_objects: 15}
  - name: shaping-5to20-nodyn-dagger-n20
    task: shaping-5to20-nodyn
    recipe: dagger
    label: shaping, 20 of 20 balls present, no dynamics, one policy taught by DAgger over 5-20 balls (issue 12; at 20 also
      issue 14's 20-ball row, target 0.85)
    target: {kind: score, threshold: 0.8}
    thesis: failed for N != 10
    n_objects: 20
    reference:
      task: shaping-nodyn
      params: {n_objects: 20}
  - name: shaping-5to15-nodyn-dagger-n20
    task: shaping-5to15-nodyn
    recipe: dagger
    label: 'shaping, 20 balls, no dynamics: the policy taught by DAgger over 5-15 balls, at a count it never saw (issue
      12)'
    target: {kind: score, threshold: 0.7}
    thesis: '-'
    eval_params: {n_objects: 20}
    reference:
      task: shaping-nodyn
      params: {n_objects: 20}
  - name: mixing-4to20-nodyn-dagger-n4
    variant: true
    task: mixing-4to20-nodyn
    recipe: dagger-pairs
    label: mixing, 2 + 2 of 20 balls present, no dynamics, one pair-message policy taught by DAgger over 4-20 balls (issue
      12)
    target: {kind: score, threshold: 0.6}
    thesis: '-'
    n_objects: 4
    reference:
      task: mixing-nodyn
      params: {n_red: 2, n_blue: 2}
  - name: mixing-4to20-nodyn-dagger-n6
    variant: true
    task: mixing-4to20-nodyn
    recipe: dagger-pairs
    label: mixing, 3 + 3 of 20 balls present, no dynamics, one pair-message policy taught by DAgger over 4-20 balls (issue
      12)
    target: {kind: score, threshold: 0.6}
    thesis: '-'
    n_objects: 6
    reference:
      task: mixing-nodyn
      params: {n_red: 3, n_blue: 3}
  - name: mixing-4to20-nodyn-dagger-n8
    variant: true
    task: mixing-4to20-nodyn
    recipe: dagger-pairs
    label: mixing, 4 + 4 of 20 balls present, no dynamics, one pair-message policy taught by DAgger over 4-20 balls (issue
      12)
    target: {kind: score, threshold: 0.6}
    thesis: '-'
    n_objects: 8
    reference:
      task: mixing-nodyn
      params: {n_red: 4, n_blue: 4}
  - name: mixing-4to20-nodyn-dagger-n10
    variant: true
    task: mixing-4to20-nodyn
    recipe: dagger-pairs
    label: mixing, 5 + 5 of 20 balls present, no dynamics, one pair-message policy taught by DAgger over 4-20 balls (issue
      12)
    target: {kind: score, threshold: 0.6}
    thesis: '-'
    n_objects: 10
    reference:
      task: mixing-nodyn
      params: {n_red: 5, n_blue: 5}
  - name: mixing-4to20-nodyn-dagger-n12
    variant: true
    task: mixing-4to20-nodyn
    recipe: dagger-pairs
    label: mixing, 6 + 6 of 20 balls present, no dynamics, one pair-message policy taught by DAgger over 4-20 balls (issue
      12)
    target: {kind: score, threshold: 0.6}
    thesis: '-'
    n_objects: 12
    reference:
      task: mixing-nodyn
      params: {n_red: 6, n_blue: 6}
  - name: mixing-4to20-nodyn-dagger-n14
    variant: true
    task: mixing-4to20-nodyn
    recipe: dagger-pairs
    label: mixing, 7 + 7 of 20 balls present, no dynamics, one pair-message policy taught by DAgger over 4-20 balls (issue
      12)
    target: {kind: score, threshold: 0.6}
    thesis: '-'
    n_objects: 14
    reference:
      task: mixing-nodyn
      params: {n_red: 7, n_blue: 7}
  - name: mixing-4to20-nodyn-dagger-n16
    variant: true
    task: mixing-4to20-nodyn
    recipe: dagger-pairs
    label: mixing, 8 + 8 of 20 balls present, no dynamics, one pair-message policy taught by DAgger over 4-20 balls (issue
      12)
    target: {kind: score, threshold: 0.6}
    thesis: '-'
    n_objects: 16
    reference:
      task: mixing-nodyn
      params: {n_red: 8, n_blue: 8}
  - name: mixing-4to20-nodyn-dagger-n18
    variant: true
    task: mixing-4to20-nodyn
    recipe: dagger-pairs
    label: mixing, 9 + 9 of 20 balls present, no dynamics, one pair-message policy taught by DAgger over 4-20 balls (issue
      12)
    target: {kind: score, threshold: 0.6}
    thesis: '-'
    n_objects: 18
    reference:
      task: mixing-nodyn
      params: {n_red: 9, n_blue: 9}
  - name: mixing-4to20-nodyn-dagger-n20
    task: mixing-4to20-nodyn
    recipe: dagger-pairs
    label: mixing, 10 + 10 of 20 balls present, no dynamics, one pair-message policy taught by DAgger over 4-20 balls (issue
      12)
    target: {kind: score, threshold: 0.6}
    thesis: '-'
    n_objects: 20
    reference:
      task: mixing-nodyn
      params: {n_red: 10, n_blue: 10}
  - name: shaping
    task: shaping
    recipe: scratch
    label: 'shaping, 10 balls, dynamics, forces mode: end-to-end RL (issue 13''s comparison row, reported at 300k steps)'
    target: {kind: score, threshold: 0.85}
    thesis: failed
  - name: shaping-hier-ft
    task: shaping-hier-mean
    recipe: finetune
    algos: [sac]   # its DDPG entry started from a DDPG agent never shipped (dropped)
    label: 'shaping, 10 balls, dynamics, coils mode: the shipped shaping-nodyn planner fine-tuned through PID + allocator
      (issue 13)'
    target: {kind: score, threshold: 0.85}
    thesis: failed
  - name: shaping-hier-dagger
    task: shaping-hier
    recipe: dagger
    label: 'shaping, 10 balls, dynamics, coils mode: the shaping-nodyn-dagger planner taught again by DAgger through PID
      + allocator (issue 13)'
    target: {kind: score, threshold: 0.85}
    thesis: failed
  - name: mixing-hier-dagger
    task: mixing-hier
    recipe: dagger
    label: 'mixing, 5 + 5, dynamics, coils mode: the mixing-nodyn-dagger planner taught again by DAgger through PID + allocator
      (issue 13)'
    target: {kind: score, threshold: 0.65}
    thesis: failed
  - name: mixing-hier-dagger-pairs
    task: mixing-hier
    recipe: dagger-pairs
    algos: [sac]   # its DDPG entry started from a DDPG agent never shipped (dropped)
    label: 'mixing, 5 + 5, dynamics, coils mode: the mixing-nodyn-dagger-pairs planner (pair messages) taught again by
      DAgger through PID + allocator (issue 13)'
    target: {kind: score, threshold: 0.65}
    thesis: failed
  - name: shaping-20-nodyn
    task: shaping-20-nodyn
    recipe: scratch
    label: shaping, 20 balls, no dynamics
    target: {kind: score, threshold: 0.85}
    thesis: learned
  - name: mixing-nodyn
    task: mixing-nodyn
    recipe: scratch
    label: mixing, 5 + 5, no dynamics
    target: {kind: score, threshold: 0.7}
    thesis: learned (gradient controller 0.78)
  - name: mixing-nodyn-dagger
    task: mixing-nodyn
    recipe: dagger
    label: mixing, 5 + 5, no dynamics, learned from the gradient planner (DAgger; no RL update)
    target: {kind: score, threshold: 0.7}
    thesis: learned (RL; gradient controller 0.78)
  - name: mixing-nodyn-dagger-pairs
    task: mixing-nodyn
    recipe: dagger-pairs
    label: mixing, 5 + 5, no dynamics, learned from the gradient planner (DAgger; set policy with two-layer pair messages)
    target: {kind: score, threshold: 0.7}
    thesis: learned (RL; gradient controller 0.78)
  - name: mixing-nodyn-dagger-n4
    variant: true
    task: mixing-nodyn
    recipe: dagger
    label: 'mixing, 2 + 2, no dynamics: the 5 + 5 DAgger policy unchanged (issue 12: one policy, >= 0.6 at every count)'
    target: {kind: score, threshold: 0.6}
    thesis: '-'
    eval_params: {n_red: 2, n_blue: 2}
    reference:
      task: mixing-nodyn
      params: {n_red: 2, n_blue: 2}
  - name: mixing-nodyn-dagger-n20
    variant: true
    task: mixing-nodyn
    recipe: dagger
    label: 'mixing, 10 + 10, no dynamics: the 5 + 5 DAgger policy unchanged (issue 12: one policy, >= 0.6 at every count)'
    target: {kind: score, threshold: 0.6}
    thesis: '-'
    eval_params: {n_red: 10, n_blue: 10}
    reference:
      task: mixing-nodyn
      params: {n_red: 10, n_blue: 10}
  - name: mixing-nodyn-dagger-pairs-n4
    variant: true
    task: mixing-nodyn
    recipe: dagger-pairs
    label: 'mixing, 2 + 2, no dynamics: the 5 + 5 DAgger policy (pair messages) unchanged (issue 12: one policy, >= 0.6
      at every count)'
    target: {kind: score, threshold: 0.6}
    thesis: '-'
    eval_params: {n_red: 2, n_blue: 2}
    reference:
      task: mixing-nodyn
      params: {n_red: 2, n_blue: 2}
  - name: mixing-nodyn-dagger-pairs-n20
    variant: true
    task: mixing-nodyn
    recipe: dagger-pairs
    label: 'mixing, 10 + 10, no dynamics: the 5 + 5 DAgger policy (pair messages) unchanged (issue 12: one policy, >= 0.6
      at every count)'
    target: {kind: score, threshold: 0.6}
    thesis: '-'
    eval_params: {n_red: 10, n_blue: 10}
    reference:
      task: mixing-nodyn
      params: {n_red: 10, n_blue: 10}
  - name: brownian-coverage
    task: brownian-coverage
    recipe: scratch
    label: Brownian motion, 5 balls, 20 s, the coverage so far in the observation (issue 13; reference SMC)
    target: {kind: success, threshold: 0.7}
    thesis: '-'
  # residual RL (issue 29): trained and recorded by benchmarks/residual.py, 30,000 env steps, read as they are
  - name: shaping-residual
    task: shaping
    recipe: residual
    algos: [sac, ddpg, tqc, crossq]  # issue 31: one shaping recipe across SAC, DDPG and sb3-contrib's TQC, CrossQ
    label: 'shaping, 10 balls, dynamics, forces mode: the gradient controller plus a learned residual (issue 29)'
    target: {kind: score, threshold: 0.97, every_seed: true}
    thesis: '-'
    records: residual
  - name: shaping-residual-arrangement
    task: shaping
    recipe: residual-arrangement
    algos: [sac, ddpg, tqc, crossq]  # as the residual row: the same entries, another teacher
    label: 'shaping, 10 balls, dynamics, forces mode: the planned arrangement (ArrangementController), its best classical controller, plus a learned residual (issue 29)'
    target: {kind: score, threshold: 0.97, every_seed: true}
    thesis: '-'
    records: residual
  - name: mixing-residual
    task: mixing
    recipe: residual
    label: 'mixing, 5 + 5, dynamics, forces mode: the planned arrangement (ArrangementController) plus a learned residual (issue 29)'
    target: {kind: score, threshold: 0.85, every_seed: true}
    thesis: '-'
    records: residual
  - name: mixing-nodyn-residual
    task: mixing-nodyn
    recipe: residual
    label: 'mixing, 5 + 5, no dynamics: the planned arrangement (ArrangementController) plus a learned residual (issue 29)'
    target: {kind: score, threshold: 0.88, every_seed: true}
    thesis: '-'
    records: residual
  - name: shaping-nodyn-residual
    task: shaping-nodyn
    recipe: residual
    label: 'shaping, 10 balls, no dynamics: the planned arrangement (ArrangementController) plus a learned residual (issue 29)'
    target: {kind: score, threshold: 0.97, every_seed: true}
    thesis: '-'
    records: residual
  - name: shaping-hier-residual
    task: shaping-hier
    recipe: residual
    label: 'shaping, 10 balls, dynamics, coils mode: the hierarchical controller plus a learned residual (issue 29)'
    target: {kind: score, threshold: 0.95, every_seed: true}
    thesis: '-'
    records: residual
  - name: shaping-hier-real-residual
    task: shaping-hier-real
    recipe: residual
    label: 'shaping, coils mode, as the real platform senses it: the hierarchical controller plus a learned residual (issue 29)'
    target: {kind: score, threshold: 0.93, every_seed: true}
    thesis: '-'
    records: residual
  - name: mixing-hier-residual
    task: mixing-hier
    recipe: residual
    label: 'mixing, 5 + 5, coils mode: the hierarchical controller plus a learned residual (issue 29)'
    target: {kind: score, threshold: 0.8, every_seed: true}
    thesis: '-'
    records: residual
  - name: mixing-hier-residual-mined
    task: mixing-hier
    recipe: residual-mined
    algos: [sac, ddpg]  # piloted with DDPG (ablation.md, study residual-mined); SAC takes its settings
    label: 'mixing, 5 + 5, coils mode: residual on a training set rich in the teacher''s jams (issue 29)'
    target: {kind: score, threshold: 0.8, every_seed: true}
    thesis: '-'
    records: residual
  - name: shaping-20-hier-residual
    task: shaping-20-hier
    recipe: residual
    label: 'shaping, 20 balls, coils mode: the arrangement planner plus a learned residual (issue 29; target the gradient-flow planner''s 0.929 + 0.03)'
    target: {kind: score, threshold: 0.959, every_seed: true}
    thesis: '-'
    records: residual
