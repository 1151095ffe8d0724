# seed 001 §4.1's gains as printed (k_f = 0.01, k4 = 0.5, no forgetting) with k3 read as 7×7
# joint-space damping on s: whether the paper's gains were divergent only under the task-space
# reading of k3 (issue 14, item 3; docs/results.md, "k3 in the joints").
controller: adaptive-tde
name: adaptive-tde-seed001-gains-k3-joint
description: seed 001 §4.1 gains as printed, k3 as joint-space damping
gains:
  k1: 20
  k2: 70
  k3: 18
  k3_space: joint
  beta: 10
  k4: 0.5
  k4_forgetting_time_s: 0     # eq. 25 as printed: no forgetting
  k_f: [0.01, 0.01, 0.01, 0.01, 0.01]
  lambda: 5
  tde_cutoff_hz: 5
  null_space_gain: 2
  armature_fraction: 0.5
# γ̂ stays within ±30 % of the nominal upper-arm and forearm lengths and ±5 cm of the nominal
# tool offset (a hand cuff cannot be further off than that).
adaptation_bounds:
  length_fraction: 0.3
  tool_m: 0.05
