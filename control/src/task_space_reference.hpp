// The task-space reference both Cartesian laws build from the estimated kinematics (a private
// header of control/src): Ĵ in the camera frame, the task errors and the required task velocity,
// the joint reference velocity through Ĵ⁺ with the null-space posture pull, and the sliding vector.
// Seed 001 numbers them (9–17); Cheah, Liu and Slotine's adaptive Jacobian law uses the same
// ẋ_r = ẋ_d − α Δx, q̇_r = Ĵ⁺ ẋ_r and s = q̇ − q̇_r (α is seed 001's β).
#pragma once

#include "exoservo/control/controller.hpp"
#include "exoservo/kinematics/jacobian.hpp"
#include "exoservo/kinematics/pseudo_inverse.hpp"
#include "exoservo/kinematics/regressor.hpp"

namespace exoservo::control::task_space {

inline constexpr double kOrientationLength = 0.1;  // m: about a hand's length

template <int M>
using VectorM = Eigen::Matrix<double, M, 1>;
template <int M>
using MatrixM7 = Eigen::Matrix<double, M, core::kDof>;
template <int M>
using Matrix7M = Eigen::Matrix<double, core::kDof, M>;

/// Ĵ and its derivative in the camera frame, the task's M rows. The pose task's orientation rows
/// are in metres: the displacement of a point kOrientationLength from the hand for a small
/// rotation. With rotations in radians, the same k1, k2, k3 and β would make the orientation loop
/// (1/L)² ≈ 100 times stiffer than the position loop, which the delayed loop cannot carry.
template <int M>
struct TaskJacobian {
  MatrixM7<M> J;
  MatrixM7<M> J_dot;
};

template <int M>
inline TaskJacobian<M> task_jacobian(const adaptive::EstimatedKinematics& model, const Vector7& dq) noexcept {
  const Matrix3 R = model.T_cam_base().linear();
  const core::Matrix67 J_base = kinematics::tool_jacobian(model.frames());
  const core::Matrix67 J_dot_base = kinematics::tool_jacobian_derivative(model.frames(), dq);
  TaskJacobian<M> out;
  out.J.template topRows<3>() = R * J_base.topRows<3>();
  out.J_dot.template topRows<3>() = R * J_dot_base.topRows<3>();
  if constexpr (M == 6) {  // the position task has no use for the angular rows
    out.J.template bottomRows<3>() = R * J_base.bottomRows<3>();
    out.J_dot.template bottomRows<3>() = R * J_dot_base.bottomRows<3>();
    out.J.template bottomRows<3>() *= kOrientationLength;
    out.J_dot.template bottomRows<3>() *= kOrientationLength;
  }
  return out;
}

/// Errors (9), the required task velocity and acceleration (10, 11), the sliding vector (13).
template <int M>
struct TaskErrors {
  VectorM<M> e;       // e_x = x̂ − x_d
  VectorM<M> e_dot;   // ė̂_x = Ĵ q̇ − ẋ_d (12)
  VectorM<M> xr_dot;  // ẋ_r (10)
  VectorM<M> xr_ddot; // ẍ_r (11)
  VectorM<M> s_x;     // ŝ_x (13, 21)
};

template <int M>
inline TaskErrors<M> task_errors(const ControlInput& in, const MatrixM7<M>& J, double beta) noexcept {
  const CartesianReference& ref = in.cartesian_reference;
  VectorM<M> xd_dot;
  VectorM<M> xd_ddot;
  TaskErrors<M> t;
  t.e.template head<3>() = in.T_cam_tool.translation() - ref.x;
  xd_dot.template head<3>() = ref.dx;
  xd_ddot.template head<3>() = ref.ddx;
  if constexpr (M == 6) {
    const Eigen::AngleAxisd error(in.T_cam_tool.linear() * ref.R.transpose());
    t.e.template tail<3>() = kOrientationLength * error.angle() * error.axis();
    xd_dot.template tail<3>().setZero();  // the orientation is held
    xd_ddot.template tail<3>().setZero();
  }
  t.e_dot = J * in.state.dq - xd_dot;
  t.xr_dot = xd_dot - beta * t.e;
  t.xr_ddot = xd_ddot - beta * t.e_dot;
  t.s_x = t.e_dot + beta * t.e;
  return t;
}

/// The joint-space reference velocity and acceleration (15, 16) with the null-space posture pull,
/// and the joint sliding vector s (17).
struct JointReference {
  Vector7 eta_r_dot;
  Vector7 eta_r_ddot;
  Vector7 s;
  double manipulability = 0.0;
};

template <int M>
inline JointReference joint_reference(const TaskJacobian<M>& task, const TaskErrors<M>& err, const ControlInput& in,
                               const Vector7& q_posture, double null_space_gain,
                               const kinematics::DampingPolicy& damping) noexcept {
  const MatrixM7<M>& J = task.J;
  const MatrixM7<M>& J_dot = task.J_dot;
  const Vector7& q = in.state.q;
  const Vector7& dq = in.state.dq;
  kinematics::PseudoInverse<M> pinv;
  kinematics::damped_pseudo_inverse<M>(J, damping, pinv);  // Ĵ⁺ (15)
  const Matrix7M<M>& J_pinv = pinv.J_pinv;
  // Null space: pull the redundant degrees toward the posture, N = I − J⁺J applied to ν.
  const Vector7 nu = null_space_gain * (q_posture - q);
  const Vector7 nu_dot = -null_space_gain * dq;
  // (15) with the null-space pull, η̇_r = J⁺ẋ_r + N ν, and its derivative (16),
  // η̈_r = J⁺ẍ_r + J̇⁺ẋ_r + Ṅ ν + N ν̇ with Ṅ = −(J̇⁺J + J⁺J̇),
  // regrouped so that only matrix–vector products are formed (not N, Ṅ or J̇⁺, 7×7 and 7×M):
  //   η̇_r = J⁺ w + ν,  η̈_r = J⁺ (ẍ_r − J̇ν − Jν̇) + J̇⁺ w + ν̇,  w = ẋ_r − Jν.
  // J̇⁺ w from d/dt [Jᵀ A⁻¹] = J̇ᵀ A⁻¹ − J⁺ Ȧ A⁻¹, A = J Jᵀ + λ² I, Ȧ = J̇Jᵀ + JJ̇ᵀ, with λ held:
  // the full derivative adds 2λλ̇·I, which is zero away from singularities (λ = 0) and left out
  // inside the damped region, where λ follows the manipulability and J̇⁺ is then approximate
  // (seed 001 eq. 16 has no damping; the damping is Nakamura & Hanafusa's).
  const VectorM<M> w = err.xr_dot - J * nu;
  const VectorM<M> A_inv_w = pinv.A_inv * w;
  const VectorM<M> A_dot_A_inv_w = J_dot * (J.transpose() * A_inv_w) + J * (J_dot.transpose() * A_inv_w);
  const Vector7 J_pinv_dot_w = J_dot.transpose() * A_inv_w - J_pinv * A_dot_A_inv_w;
  JointReference r;
  r.eta_r_dot = J_pinv * w + nu;                                          // (15) with the null-space pull
  r.eta_r_ddot = J_pinv * VectorM<M>(err.xr_ddot - J_dot * nu - J * nu_dot) + J_pinv_dot_w + nu_dot;  // (16), the same
  r.s = dq - r.eta_r_dot;                                                                        // (17)
  r.manipulability = pinv.manipulability;
  return r;
}

}  // namespace exoservo::control::task_space
