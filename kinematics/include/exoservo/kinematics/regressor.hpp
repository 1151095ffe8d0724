// The kinematic regressor of Brahmi et al. 2018, eq. (5): the tool's linear velocity is linear in
// the kinematic parameters, ẋ = J_v(q; γ_k) q̇ = Q(q, q̇) γ_k.
//
// Why these parameters: with the modified DH convention every length enters the tool position
// through a direction that depends on q only, p = Σ (a_{i-1} x_{i-1} + d_i z_i) + R_7 t. For the
// ETS-MARSE (Table 1: all a = 0) that is p = d_s z_1 + d_e z_3 + d_w z_5 + R_7 t. z_1 is constant
// (joint 1 turns about it), so d_s never reaches the velocity and cannot be identified from it; the
// identifiable set is γ_k = (d_e, d_w, t_x, t_y, t_z): upper-arm length, forearm length and the
// tool offset t in frame 7. Angular velocity does not depend on any length. A camera whose scale
// is unknown multiplies all five, which is why the scale is absorbed into γ_k by the adaptive
// layer rather than given a column of its own (it would make Q bilinear).
#pragma once

#include "exoservo/kinematics/forward_kinematics.hpp"

namespace exoservo::kinematics {

inline constexpr int kKinematicParameters = 5;
using Vector5 = Eigen::Matrix<double, kKinematicParameters, 1>;
using Matrix35 = Eigen::Matrix<double, 3, kKinematicParameters>;

/// Indices into γ_k.
enum KinematicParameter : int { kUpperArm = 0, kForearm = 1, kToolX = 2, kToolY = 3, kToolZ = 4 };

/// Joints whose d_i are γ_k's lengths (1-based, Table 1): d_3 = d_e, d_5 = d_w.
inline constexpr int kUpperArmJoint = 3;
inline constexpr int kForearmJoint = 5;

/// γ_k of a model.
Vector5 kinematic_parameters(const RobotModel& model) noexcept;

/// The model with γ_k replaced (lengths d_3, d_5 and the tool translation).
RobotModel with_kinematic_parameters(const RobotModel& model, const Vector5& gamma);
/// The model's chain lengths with γ_k's in place of d_3, d_5 and the tool offset.
ChainLengths chain_lengths(const RobotModel& model, const Vector5& gamma) noexcept;

/// W(q) with p_tool = p_fixed(q) + W(q) γ_k (base frame). For the ETS-MARSE p_fixed = d_s z_1.
Matrix35 position_regressor(const Frames& frames) noexcept;

/// The part of the tool position that γ_k does not scale: p_fixed(q) = p_tool − W(q) γ_k.
Vector3 fixed_position(const RobotModel& model, const Frames& frames) noexcept;

/// Q(q, q̇) = dW/dt, so that v_tool = v_fixed + Q γ_k; v_fixed ≡ 0 for the ETS-MARSE.
Matrix35 velocity_regressor(const Frames& frames, const Vector7& dq) noexcept;

}  // namespace exoservo::kinematics
