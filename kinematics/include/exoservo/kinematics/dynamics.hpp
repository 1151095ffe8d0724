// Rigid-body dynamics M(q) q̈ + C(q, q̇) q̇ + G(q) = τ (Brahmi et al. 2018 eq. (1) without
// friction and disturbance; Rahman et al. eq. (1)). Recursive Newton–Euler (Craig 1989, §6.5) in
// link frames for inverse dynamics, C q̇ and G; composite-rigid-body algorithm for M.
// Each joint's reflected rotor inertia (Joint::armature) adds to the diagonal of M.
// Call forward_kinematics first. Real-time safe unless noted.
#pragma once

#include "exoservo/kinematics/forward_kinematics.hpp"

namespace exoservo::kinematics {

using core::Matrix7;

/// Joint-space inertia matrix M(q), symmetric positive definite.
Matrix7 mass_matrix(const RobotModel& model, const Frames& frames) noexcept;

/// Coriolis and centrifugal torque C(q, q̇) q̇.
Vector7 coriolis_torque(const RobotModel& model, const Frames& frames, const Vector7& dq) noexcept;

/// Gravity torque G(q).
Vector7 gravity_torque(const RobotModel& model, const Frames& frames) noexcept;

/// τ = M q̈ + C q̇ + G by recursive Newton–Euler.
Vector7 inverse_dynamics(const RobotModel& model, const Frames& frames, const Vector7& dq, const Vector7& ddq) noexcept;

/// q̈ = M⁻¹ (τ − C q̇ − G).
Vector7 forward_dynamics(const RobotModel& model, const Frames& frames, const Vector7& dq, const Vector7& tau) noexcept;

/// The Coriolis matrix built from the Christoffel symbols of M, so that Ṁ − 2C is skew-symmetric.
/// Not for the tick (15 Newton–Euler passes): the controllers need only C q̇.
Matrix7 coriolis_matrix(const RobotModel& model, const Frames& frames, const Vector7& dq) noexcept;

/// Kinetic energy ½ q̇ᵀ M q̇, J.
double kinetic_energy(const RobotModel& model, const Frames& frames, const Vector7& dq) noexcept;

/// Potential energy −Σ m_i gᵀ c_i, J (zero at the base origin).
double potential_energy(const RobotModel& model, const Frames& frames) noexcept;

}  // namespace exoservo::kinematics
