# The conventional controller of seed 001's comparison (its refs. [10, 12, 13]): adaptive Jacobian
# tracking with uncertain kinematics and dynamics, Cheah, Liu and Slotine, Int. J. Robot. Res. 25
# (2006) 283–296; control/adaptive_jacobian_controller.hpp has the law and its Lyapunov function.
# Seed 001 gives no gains for it. Chosen on this plant (reaching, s1, rendered camera; docs/results.md,
# Seed 001): α is adaptive-tde's β; K_s = 20 and K_p = 2000 from a sweep (K_s = 40 trips the
# torque limit; docs/experiments/adaptive_jacobian_sweep.sh: a stiffer K_p tracks up to 0.2 mm
# better for 20–60 % more torque above 10 Hz and no more margin to the shoulder's rating);
# the adaptation rates let γ̂ move some centimetres and the masses some tenths of a kilogram over a
# session (ten times the dynamic rates stops the task).
controller: adaptive-jacobian
name: adaptive-jacobian
description: adaptive Jacobian tracking (Cheah, Liu and Slotine 2006), kinematic and dynamic adaptation
gains:
  kp: 2000       # K_p, N/m on the task error Δx
  kv: 30         # K_v, N·s/m on Δẋ̂ = Ĵ q̇ − ẋ_d
  alpha: 10      # α of ẋ_r = ẋ_d − α Δx, 1/s
  ks: 20         # K_s, N·m·s/rad on s = q̇ − q̇_r
  null_space_gain: 2
  kinematic_rate: [0.005, 0.005, 0.005, 0.005, 0.005]   # L_k, m/N
  dynamic_rate: {mass: 1.0, first_moment: 0.5, inertia: 0.05, rotor: 0.01}   # L_d by kind
adaptation_bounds:
  length_fraction: 0.3
  tool_m: 0.05
