# PID of Rahman et al. (seed 000) §IV, gains as printed there (Fig. 7 experiments).
# τ = Kp E + Ki ∫E dt + Kd Ė with E = θ_d − θ (eq. 6). No model.
controller: pid
description: joint PID, seed 000 gains
gains:
  kp: [250, 550, 100, 500, 250, 70, 30]
  ki: [40, 250, 25, 400, 100, 40, 10]
  kd: [30, 25, 10, 35, 10, 5.0, 5.0]
