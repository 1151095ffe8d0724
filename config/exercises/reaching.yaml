# The reaching task of Brahmi et al. 2018 §4.1: initial position → target A → target B → target C
# → initial position, in Cartesian space, with a rest at each target and minimum-jerk timing.
# Targets are offsets from where the hand starts, in the base frame (x0 forward when the shoulder
# is at 0°, y0 toward the arm's side, z0 down: negative z is up), metres. Reachable, with every
# joint 5° inside its workspace, for every shipped subject (checked when the file is loaded and in
# tests/control).
name: reaching
description: "reach to A (forward), B (up and out), C (in), and back, seed 001 §4.1"
space: cartesian
task: position
rest_deg: [30, 30, 0, 90, 0, -5, 0]
max_speed_m_s: 0.08
dwell_s: 1.0
repetitions: 1
targets:
  - {name: A, offset_m: [0.10, 0.04, -0.04]}
  - {name: B, offset_m: [0.06, 0.12, -0.10]}
  - {name: C, offset_m: [0.08, -0.06, -0.08]}
