# Activity of daily living: bring the hand to the mouth and back (eating, drinking), twice.
# Offsets from the starting hand position, base frame (z0 down: negative z is up), metres; the
# lift keeps the elbow 5° inside its workspace for upper arms and forearms ±10 % of nominal
# (tests/control/cartesian_exercise_test.cpp).
name: hand-to-mouth
description: "hand to mouth and back, twice (eating, drinking)"
space: cartesian
task: position
rest_deg: [30, 20, 0, 80, 0, -5, 0]
max_speed_m_s: 0.10
dwell_s: 1.0
repetitions: 2
targets:
  - {name: mouth, offset_m: [-0.06, -0.05, -0.20]}
