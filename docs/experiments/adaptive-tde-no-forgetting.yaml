# adaptive-tde with the recursive estimator exactly as eq. 25 prints it (no forgetting). Not
# shipped: a slow oscillation grows until the supervisor stops the exercise (torque limit, joint
# 2): at t = 10.9 s of `reaching` with --camera ideal, at t = 17.5 s of reaching-3x.yaml with the
# rendered camera (docs/results.md, "Recursive estimator").
controller: adaptive-tde
name: adaptive-tde-no-forgetting
description: "adaptive-tde with eq. 25 as printed, no forgetting"
gains:
  k1: 20
  k2: 70
  k3: 18
  beta: 10
  k4: 0.01                 # §4.1: 0.5 (see above)
  k4_forgetting_time_s: 0     # eq. 25 as printed: a pure integrator of s
  k_f: [100, 100, 100, 100, 100]   # §4.1: 0.01 (see above)
  lambda: 5
  tde_cutoff_hz: 5
  null_space_gain: 2
  armature_fraction: 0.5
# γ̂ stays within ±30 % of the nominal upper-arm and forearm lengths and ±5 cm of the nominal
# tool offset (a hand cuff cannot be further off than that).
adaptation_bounds:
  length_fraction: 0.3
  tool_m: 0.05
