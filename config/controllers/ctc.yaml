# Computed torque with an integral term, Rahman et al. (seed 000) eq. (4), gains from §IV
# (printed as diag[...] × 100). Uses the nominal model (config/sim/default.yaml, nominal:).
controller: ctc
description: computed torque with integral term, seed 000 eq. (4) and gains
gains:
  kp: [1800, 2500, 2000, 4500, 9000, 15000, 20000]
  kv: [150, 150, 100, 250, 100, 500, 700]
  ki: [1500, 2800, 1800, 4200, 9000, 15000, 20000]
