# The sample's exercise (datasets/samples/README.md): the first target of the reaching task of
# Brahmi et al. 2018 §4.1 (config/exercises/reaching.yaml), a fifth of the way there, and back:
# a few seconds of Cartesian reaching under adaptive visual TDE control.
name: reach-short
description: "a fifth of the way to target A of the reaching task, and back"
space: cartesian
task: position
rest_deg: [30, 30, 0, 90, 0, -5, 0]
max_speed_m_s: 0.08
dwell_s: 0.1
repetitions: 1
targets:
  - {name: A, offset_m: [0.02, 0.008, -0.008]}
