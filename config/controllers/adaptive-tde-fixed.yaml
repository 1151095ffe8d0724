# adaptive-tde with the kinematic adaptation (eq. 22) frozen: γ̂ stays at the nominal lengths and
# tool offset (the adaptation bounds are the nominal values themselves), everything else as
# adaptive-tde.yaml. It is the baseline that shows what adapting the kinematics buys (issue 14,
# item 4; docs/results.md, "Does the adaptation matter").
# Adaptive visual tracking with time delay estimation and the recursive estimator, Brahmi et al.
# 2018 (seed 001) eqs. (10)–(27). k1 = 20, k2 = 70, k3 = 18, β = 10 are §4.1's. Two of §4.1's
# gains are not used as printed, because on this plant they diverge (docs/results.md, "Seed 001
# gains"; docs/experiments/adaptive-tde-seed001-gains.yaml reproduces it):
#   k_f = 0.01 enters eq. (22) as k_f⁻¹ = 100, and its tracking term acts on a camera error
#     75–110 ms old: γ̂ runs to its bounds. k_f ≤ 3 diverges, k_f = 10 is stable but close;
#     k_f = 30 keeps a factor of 10 and adapts three times faster than the 100 shipped before,
#     with less error in 9 of 10 runs, within the spread over seeds (docs/results.md, "Does the
#     adaptation matter");
#   k4 = 0.5 per tick in eq. (25) makes ε̂ grow without bound within 0.3 s (it is a discrete
#     integrator of s, gain k4 per 0.5 ms, inside the delayed loop). Even k4 = 0.01 builds a slow
#     oscillation that grows until the supervisor stops the task, so ε̂ also forgets over 0.5 s
#     (σ-modification: ε̂ ← ρ ε̂ + k4 s, ρ = exp(−t_d/τ); adaptive/time_delay_estimation.hpp).
# k1, k2, k3 act on task-space vectors (3 or 6 rows): control/adaptive_tde_controller.hpp explains
# the reading of §4.1's "k3 = 18 I_{7×7}".
# Λ (the filter of eq. 6), the TDE filter, the null-space gain and M̄'s rotor inertia are not in
# the paper: Λ = 5 /s averages the 30 Hz camera over a few frames, the TDE low-pass at 5 Hz
# keeps the torque above 10 Hz five times below the drive filter's (a higher cutoff buys back the
# wrist's orientation error with torque: docs/results.md, "Joint observer"), the posture pull
# 2 /s is slow beside the task (β = 10 /s), and M̄ holds half the catalogue rotor inertia (the
# full value makes the delayed loop unstable).
controller: adaptive-tde
name: adaptive-tde-fixed
description: adaptive-tde with γ̂ frozen at the nominal kinematics (no adaptation, eq. 22 held)
gains:
  k1: 20
  k2: 70
  k3: 18
  beta: 10
  k4: 0.01                 # §4.1: 0.5 (see above)
  k4_forgetting_time_s: 0.5   # ε̂ forgets over 0.5 s (not in eq. 25: see above)
  k_f: [30, 30, 30, 30, 30]   # §4.1: 0.01 (see above)
  lambda: 5
  tde_cutoff_hz: 5
  null_space_gain: 2
  armature_fraction: 0.5
  tde_on_sent_torque: true   # eq. (24)'s U(t − t_d) is the torque the supervisor sent (issue 14, item 1)
# γ̂ cannot leave the nominal kinematics: the adaptation is frozen.
adaptation_bounds:
  length_fraction: 0
  tool_m: 0
