# Activity of daily living: reach forward and up to a shelf, hold, come back (6-D task: the hand
# keeps its starting orientation, as when carrying a cup). Offsets from the starting hand position,
# base frame (z0 down: negative z is up), metres.
name: reach-to-shelf
description: "reach forward and up to a shelf keeping the hand's orientation (6-D), and back"
space: cartesian
task: pose
rest_deg: [30, 30, 0, 90, 0, -5, 0]
max_speed_m_s: 0.08
dwell_s: 1.5
repetitions: 1
targets:
  - {name: shelf, offset_m: [0.10, 0.03, -0.12]}
