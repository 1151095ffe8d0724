# §4.1's k4 = 0.5 read per camera period rather than per tick: eq. (25)'s recursion once a frame
# (t_d = 33.3 ms) has the per-tick equivalent k4 × 0.5 ms / 33.3 ms = 0.0075, and as printed it
# has no forgetting (a pure integrator). On the default plant it stops s1 and leaves s2 and s3 at
# 5.6–7.7 mm; with the shipped 0.5 s forgetting the same k4 tracks as the shipped 0.01 does
# (docs/results.md, "k3 in the joints"). Not safe to run on a person.
controller: adaptive-tde
name: adaptive-tde-k4-per-camera-period
description: adaptive-tde with eq. (25) as printed, k4 = 0.5 per camera period (0.0075 per tick), no forgetting
gains:
  k1: 20
  k2: 70
  k3: 18
  beta: 10
  k4: 0.0075               # §4.1: 0.5 per camera period (0.5 × 0.5 ms / 33.3 ms)
  k4_forgetting_time_s: 0  # eq. (25) as printed: no forgetting
  k_f: [30, 30, 30, 30, 30]   # §4.1: 0.01 (see above)
  lambda: 5
  tde_cutoff_hz: 5
  null_space_gain: 2
  armature_fraction: 0.5
  tde_on_sent_torque: true   # eq. (24)'s U(t − t_d) is the torque the supervisor sent (issue 14, item 1)
# γ̂ stays within ±30 % of the nominal upper-arm and forearm lengths and ±5 cm of the nominal
# tool offset (a hand cuff cannot be further off than that).
adaptation_bounds:
  length_fraction: 0.3
  tool_m: 0.05
