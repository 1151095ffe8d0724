// The joint reference of seed 001 (eqs. 15–17, control/src/task_space_reference.hpp), checked
// against what it is defined by, computed independently: (15) against Eigen's complete orthogonal
// decomposition pseudo-inverse and an explicit null-space projector, (16) as the time derivative of
// (15) by central differences along a moving arm.
#include <gtest/gtest.h>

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

template <int M>
Evaluated<M> evaluate(const Motion& m, double t) {
  static const kinematics::RobotModel robot = testing::shipped_robot();
  adaptive::EstimatedKinematics model(robot, Isometry3::Identity());
  model.evaluate(m.q(t));
  ControlInput in;
  in.state.q = m.q(t);
  in.state.dq = m.dq(t);
  task_space::TaskErrors<M> err{};
  err.xr_dot = m.xr_dot<M>(t);
  err.xr_ddot = m.xr_ddot<M>(t);
  kinematics::DampingPolicy undamped;
  undamped.manipulability_threshold = 0.0;  // (16) is exact only where λ = 0
  Evaluated<M> e;
  e.task = task_space::task_jacobian<M>(model, in.state.dq);
  e.ref = task_space::joint_reference<M>(e.task, err, in, m.q_posture, kNullSpaceGain, undamped);
  return e;
}

template <int M>
void check_reference_velocity() {
  const Motion m;
  for (double t : {0.0, 0.4, 1.3, 2.9}) {
    const Evaluated<M> e = evaluate<M>(m, t);
    const MatrixM7<M>& J = e.task.J;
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
