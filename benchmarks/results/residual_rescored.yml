- task: mixing-hier
  teacher: arrangement-planner
  coils_substeps: 16
  teacher_score: 0.8399
  agents:
    sac:
      score: 0.8398
      score_at_4: 0.8782
      teacher_at_4: 0.8769
    ddpg:
      score: 0.8398
      score_at_4: 0.8765
      teacher_at_4: 0.8769
- task: shaping-hier
  teacher: arrangement-planner
  coils_substeps: 16
  teacher_score: 0.9985
  agents:
    sac:
      score: 0.9985
      score_at_4: 0.9986
      teacher_at_4: 0.9985
    ddpg:
      score: 0.9985
      score_at_4: 0.9985
      teacher_at_4: 0.9985
- task: shaping-hier-real
  teacher: arrangement-planner
  coils_substeps: 16
  teacher_score: 0.991
  agents:
    sac:
      score: 0.9933
      score_at_4: 0.9972
      teacher_at_4: 0.9915
    ddpg:
      score: 0.9941
      score_at_4: 0.9978
      teacher_at_4: 0.9915
