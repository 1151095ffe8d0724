# adaptive-tde with §4.1's "k3 = 18 I_{7×7}" read literally: joint-space damping on s instead of
# k3 on the task's ŝ_x (control/adaptive_tde_controller.hpp). Issue 14, item 3; docs/results.md
# ("k3 in the joints") compares the readings:
#   exoservo sim --exercise reaching --controller docs/experiments/adaptive-tde-k3-joint.yaml
controller: adaptive-tde
name: adaptive-tde-k3-joint
description: adaptive-tde with k3 as 7x7 joint-space damping on s
gains:
  k1: 20
  k2: 70
  k3: 18
  k3_space: joint
  beta: 10
  k4: 0.01                 # §4.1: 0.5 (config/controllers/adaptive-tde.yaml says why)
  k4_forgetting_time_s: 0.5   # ε̂ forgets over 0.5 s (not in eq. 25)
  k_f: [100, 100, 100, 100, 100]   # §4.1: 0.01 (config/controllers/adaptive-tde.yaml says why)
  lambda: 5
  tde_cutoff_hz: 5
  null_space_gain: 2
  armature_fraction: 0.5
# γ̂ stays within ±30 % of the nominal upper-arm and forearm lengths and ±5 cm of the nominal
# tool offset (a hand cuff cannot be further off than that).
adaptation_bounds:
  length_fraction: 0.3
  tool_m: 0.05
