# The reaching task of config/exercises/reaching.yaml three times in a row: a longer test of the
# recursive estimator (docs/results.md, "Recursive estimator").
name: reaching-3x
description: "the reaching task of seed 001, three times in a row"
space: cartesian
task: position
rest_deg: [30, 30, 0, 90, 0, -5, 0]
max_speed_m_s: 0.08
dwell_s: 1.0
repetitions: 3
targets:
  - {name: A, offset_m: [0.10, 0.04, -0.04]}
  - {name: B, offset_m: [0.06, 0.12, -0.10]}
  - {name: C, offset_m: [0.08, -0.06, -0.08]}
