// The joint reference of seed 001 (eqs. 15–17, control/src/task_space_reference.hpp), checked
// against what it is defined by, computed independently: (15) against Eigen's complete orthogonal
// decomposition pseudo-inverse and an explicit null-space projector, (16) as the time derivative of
// (15) by central differences along a moving arm.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <cmath>

#include "exoservo/adaptive/estimated_kinematics.hpp"
#include "models.hpp"
#include "task_space_reference.hpp"

namespace exoservo::control {
namespace {

using task_space::MatrixM7;
using task_space::VectorM;

constexpr double kNullSpaceGain = 2.0;

// A smooth arm motion away from singularities, and a smooth required task velocity ẋ_r with its
// derivative ẍ_r.
struct Motion {
  Vector7 q0 = (Vector7() << 0.5, 0.6, 0.2, 1.4, 0.3, -0.2, 0.1).finished();
  Vector7 amplitude = (Vector7() << 0.3, 0.2, 0.4, 0.3, 0.5, 0.2, 0.3).finished();
  Vector7 omega = (Vector7() << 1.1, 1.7, 0.9, 2.3, 1.3, 3.1, 2.1).finished();
  Vector7 q_posture = (Vector7() << 0.4, 0.5, 0.0, 1.5, 0.0, 0.0, 0.0).finished();

  Vector7 q(double t) const { return q0 + amplitude.cwiseProduct((omega * t).array().sin().matrix()); }
  Vector7 dq(double t) const {
    return amplitude.cwiseProduct(omega).cwiseProduct((omega * t).array().cos().matrix());
  }
  template <int M>
  VectorM<M> xr_dot(double t) const {
    VectorM<M> v;
    for (int i = 0; i < M; ++i) {
      v[i] = 0.05 * std::sin((1.0 + 0.3 * i) * t + i);
    }
    return v;
  }
  template <int M>
  VectorM<M> xr_ddot(double t) const {
    VectorM<M> v;
    for (int i = 0; i < M; ++i) {
      v[i] = 0.05 * (1.0 + 0.3 * i) * std::cos((1.0 + 0.3 * i) * t + i);
    }
    return v;
  }
};

template <int M>
struct Evaluated {
  task_space::TaskJacobian<M> task;
  task_space::JointReference ref;
};

kinematics::DampingPolicy undamped() {
  kinematics::DampingPolicy policy;
  policy.manipulability_threshold = 0.0;  // (16) is exact only where λ = 0
  return policy;
}

template <int M>
Evaluated<M> evaluate(const Motion& m, double t, const kinematics::DampingPolicy& damping = undamped()) {
  static const kinematics::RobotModel robot = testing::shipped_robot();
  adaptive::EstimatedKinematics model(robot, Isometry3::Identity());
  model.evaluate(m.q(t));
  ControlInput in;
  in.state.q = m.q(t);
  in.state.dq = m.dq(t);
  task_space::TaskErrors<M> err{};
  err.xr_dot = m.xr_dot<M>(t);
  err.xr_ddot = m.xr_ddot<M>(t);
  Evaluated<M> e;
  e.task = task_space::task_jacobian<M>(model, in.state.dq);
  e.ref = task_space::joint_reference<M>(e.task, err, in, m.q_posture, kNullSpaceGain, damping);
  return e;
}

template <int M>
void check_reference_velocity() {
  const Motion m;
  for (double t : {0.0, 0.4, 1.3, 2.9}) {
    const Evaluated<M> e = evaluate<M>(m, t);
    const MatrixM7<M>& J = e.task.J;
    // J's condition number from the eigenvalues of J Jᵀ (its singular values squared), ascending.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, M, M>> eig(J * J.transpose());
    ASSERT_LT(std::sqrt(eig.eigenvalues()(M - 1) / eig.eigenvalues()(0)), 10.0) << "the bound below assumes it";
    const Eigen::Matrix<double, 7, M> J_pinv = J.completeOrthogonalDecomposition().pseudoInverse();
    const core::Matrix7 N = core::Matrix7::Identity() - J_pinv * J;
    const Vector7 expected = J_pinv * m.xr_dot<M>(t) + N * (kNullSpaceGain * (m.q_posture - m.q(t)));
    // Both are O(1) rad/s sums of products of O(1) terms: a few ulps of each, amplified by J⁺'s
    // condition number (below 10 on this path).
    EXPECT_LT((e.ref.eta_r_dot - expected).norm(), 1e-12) << "M " << M << " t " << t;
    EXPECT_LT((e.ref.s - (m.dq(t) - expected)).norm(), 1e-12) << "(17), M " << M << " t " << t;
  }
}

template <int M>
void check_reference_acceleration() {
  const Motion m;
  // Central differences: truncation h²/6 · |d³η̇_r/dt³| (about 1e-10 here) and rounding ε·|η̇_r|/h
  // (about 1e-11) against η̈_r of order 1 rad/s²: 2–4e-10 measured, held to 1e-8.
  const double h = 1e-5;
  for (double t : {0.0, 0.4, 1.3, 2.9}) {
    const Vector7 difference =
        (evaluate<M>(m, t + h).ref.eta_r_dot - evaluate<M>(m, t - h).ref.eta_r_dot) / (2.0 * h);
    const Vector7 eta_r_ddot = evaluate<M>(m, t).ref.eta_r_ddot;
    EXPECT_GT(eta_r_ddot.norm(), 0.1) << "the path moves the reference";
    EXPECT_LT((eta_r_ddot - difference).norm(), 1e-8) << "M " << M << " t " << t << "\n"
                                                     << eta_r_ddot.transpose() << "\n"
                                                     << difference.transpose();
  }
}

// In the damped region (λ > 0) (16) is the derivative with λ held, not the exact one (no finite
// difference would match it): the regrouped products must equal its matrices written out, J̇⁺ = J̇ᵀA⁻¹ − J⁺ȦA⁻¹, N = I − J⁺J and Ṅ = −(J̇⁺J + J⁺J̇), formed here with Eigen's
// inverse of A = JJᵀ + λ²I at the λ the law used. Both sides are sums of O(1) products formed in
// another order: a few ulps, times A's condition number (the damping keeps it small).
template <int M>
void check_damped_reference() {
  using MatrixM = Eigen::Matrix<double, M, M>;
  const Motion m;
  kinematics::DampingPolicy damped;
  damped.manipulability_threshold = 1.0;  // far above this arm's manipulability: always damped
  damped.max_damping = 0.05;
  for (double t : {0.0, 1.3}) {
    const Evaluated<M> e = evaluate<M>(m, t, damped);
    const MatrixM7<M>& J = e.task.J;
    const MatrixM7<M>& J_dot = e.task.J_dot;
    kinematics::PseudoInverse<M> used;
    kinematics::damped_pseudo_inverse<M>(J, damped, used);
    ASSERT_GT(used.damping, 0.0);
    const MatrixM A_inv = (J * J.transpose() + used.damping * used.damping * MatrixM::Identity()).inverse();
    const Eigen::Matrix<double, 7, M> J_pinv = J.transpose() * A_inv;
    const MatrixM A_dot = J_dot * J.transpose() + J * J_dot.transpose();
    const Eigen::Matrix<double, 7, M> J_pinv_dot = J_dot.transpose() * A_inv - J_pinv * A_dot * A_inv;
    const core::Matrix7 N = core::Matrix7::Identity() - J_pinv * J;
    const core::Matrix7 N_dot = -(J_pinv_dot * J + J_pinv * J_dot);
    const Vector7 nu = kNullSpaceGain * (m.q_posture - m.q(t));
    const Vector7 nu_dot = -kNullSpaceGain * m.dq(t);
    const Vector7 eta_r_dot = J_pinv * m.xr_dot<M>(t) + N * nu;
    const Vector7 eta_r_ddot = J_pinv * m.xr_ddot<M>(t) + J_pinv_dot * m.xr_dot<M>(t) + N_dot * nu + N * nu_dot;
    EXPECT_LT((e.ref.eta_r_dot - eta_r_dot).norm(), 1e-12) << "M " << M << " t " << t;
    EXPECT_LT((e.ref.eta_r_ddot - eta_r_ddot).norm(), 1e-11) << "M " << M << " t " << t;
  }
}

TEST(TaskSpaceReference, InTheDampedRegionItIsItsMatricesWrittenOutWithTheDampingHeld) {
  check_damped_reference<3>();
  check_damped_reference<6>();
}

TEST(TaskSpaceReference, TheJointReferenceVelocityIsThePseudoInverseWithTheNullSpacePull) {
  check_reference_velocity<3>();
  check_reference_velocity<6>();
}

TEST(TaskSpaceReference, TheJointReferenceAccelerationIsTheVelocitysTimeDerivative) {
  check_reference_acceleration<3>();
  check_reference_acceleration<6>();
}

}  // namespace
}  // namespace exoservo::control
