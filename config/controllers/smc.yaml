# Sliding mode with a boundary layer, Rahman et al. (seed 000) eq. (21); Λ and K from §IV.
# The paper gives no boundary-layer width Φ (eq. 15). Inside the layer the reaching law
# Σ̇ = −K sat(Σ/Φ) is linear with rate K/Φ; Φ = K/200 makes that 200 rad/s for every joint, a
# decade below the 2 kHz loop's Nyquist rate so the one-tick delay and actuator lag cost little
# phase (about 11° at 200 rad/s).
controller: smc
description: sliding mode with boundary layer, seed 000 eq. (21) and gains; Φ = K/200
gains:
  lambda: [15, 15, 15, 15, 15, 10, 10]
  k: [350, 300, 330, 550, 2200, 3000, 3700]
  phi: [1.75, 1.5, 1.65, 2.75, 11.0, 15.0, 18.5]
