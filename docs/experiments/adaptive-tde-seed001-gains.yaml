# adaptive-tde with every gain exactly as seed 001 §4.1 prints it (k_f = 0.01, k4 = 0.5). Not a
# shipped controller: on the simulated plant it diverges and the supervisor stops it; kept so the
# finding in docs/results.md ("Seed 001 gains") can be reproduced:
#   exoservo sim --exercise reaching --controller docs/experiments/adaptive-tde-seed001-gains.yaml
# Variants: docs/experiments/README.md.
controller: adaptive-tde
name: adaptive-tde-seed001-gains
description: adaptive-tde with every gain as seed 001 §4.1 prints it (unstable on this plant)
gains:
  k1: 20
  k2: 70
  k3: 18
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
