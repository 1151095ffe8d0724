# k3 read as 7×7 joint-space damping on s, with eq. (25) exactly as §4.1 prints it (k4 = 0.5 per
# tick, no forgetting) and the k_f = 100 shipped then. With the joint observer on (the shipped session) it
# ran `reaching` on the friendlier plant; on the default one it runs s2 and stops on s1 and s3
# (docs/results.md, "k3 in the joints"):
#   exoservo sim --controller docs/experiments/adaptive-tde-k3-joint-k4-printed.yaml
controller: adaptive-tde
name: adaptive-tde-k3-joint-k4-printed
description: k3 as joint-space damping and eq. 25 as printed (k4 = 0.5, no forgetting)
gains:
  k1: 20
  k2: 70
  k3: 18
  k3_space: joint
  beta: 10
  k4: 0.5                  # §4.1, as printed
  k4_forgetting_time_s: 0     # eq. 25 as printed: no forgetting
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
