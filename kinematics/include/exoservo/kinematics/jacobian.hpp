// Geometric Jacobians (rows 0–2 linear velocity, rows 3–5 angular velocity, both in the base
// frame) and their time derivatives J̇(q, q̇), which eq. (16) of Brahmi et al. 2018 needs through
// the derivative of the pseudo-inverse. Call forward_kinematics first.
#pragma once

#include "exoservo/kinematics/forward_kinematics.hpp"

namespace exoservo::kinematics {

using core::Matrix67;

/// Jacobian of the tool frame origin.
Matrix67 tool_jacobian(const Frames& frames) noexcept;

/// Jacobian of a point rigidly attached to frame `link` (1..7), given in that frame's coordinates.
/// Columns of joints beyond `link` are zero.
Matrix67 point_jacobian(const Frames& frames, int link, const Vector3& p_link) noexcept;

/// J̇(q, q̇) of the tool frame origin.
Matrix67 tool_jacobian_derivative(const Frames& frames, const Vector7& dq) noexcept;

/// J̇(q, q̇) of a point rigidly attached to frame `link` (1..7).
Matrix67 point_jacobian_derivative(const Frames& frames, int link, const Vector3& p_link, const Vector7& dq) noexcept;

}  // namespace exoservo::kinematics
