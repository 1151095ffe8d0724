#include "exoservo/kinematics/pseudo_inverse.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>

#include "exoservo/kinematics/jacobian.hpp"
#include "models.hpp"
#include "random_state.hpp"

namespace exoservo::kinematics {
namespace {

using testing::RandomState;

Matrix67 jacobian_at(const RobotModel& model, const Vector7& q) {
  Frames f;
  forward_kinematics(model, q, f);
  return tool_jacobian(f);
}

double spectral_norm(const Eigen::MatrixXd& m) { return Eigen::JacobiSVD<Eigen::MatrixXd>(m).singularValues()(0); }

TEST(PseudoInverse, AwayFromSingularitiesEqualsTheMoorePenroseInverse) {
  const RobotModel model = testing::shipped_robot();
  RandomState rnd(21);
  const DampingPolicy policy{1e-6, 0.02};
  int checked = 0;
  int checked3 = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const Matrix67 J = jacobian_at(model, rnd.configuration(model));
    PseudoInverse<6> out;
    damped_pseudo_inverse<6>(J, policy, out);
    if (out.damping > 0.0) {
      continue;
    }
    ++checked;
    const Eigen::MatrixXd reference = Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(J).pseudoInverse();
    EXPECT_LT((out.J_pinv - reference).norm(), 1e-8 * (1.0 + reference.norm()));
    EXPECT_LT((J * out.J_pinv - core::Matrix6::Identity()).norm(), 1e-8);
    // The position task's 3 rows take their own (closed-form) path.
    const core::Matrix37 Jv = J.topRows<3>();
    PseudoInverse<3> out3;
    damped_pseudo_inverse<3>(Jv, policy, out3);
    if (out3.damping == 0.0) {
      ++checked3;
      const Eigen::MatrixXd reference3 = Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(Jv).pseudoInverse();
      EXPECT_LT((out3.J_pinv - reference3).norm(), 1e-8 * (1.0 + reference3.norm()));
      EXPECT_LT((out3.A_inv * (Jv * Jv.transpose()) - core::Matrix3::Identity()).norm(), 1e-8);
    }
  }
  EXPECT_GT(checked, 50);  // the comparisons above must actually have run
  EXPECT_GT(checked3, 50);
}

TEST(PseudoInverse, ManipulabilityIsTheSquareRootOfDetJJt) {
  const RobotModel model = testing::shipped_robot();
  RandomState rnd(22);
  for (int trial = 0; trial < 20; ++trial) {
    const Matrix67 J = jacobian_at(model, rnd.configuration(model));
    PseudoInverse<6> out6;
    damped_pseudo_inverse<6>(J, {}, out6);
    // √det(J Jᵀ) is the product of J's singular values (an independent computation: SVD).
    EXPECT_NEAR(out6.manipulability, Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues().prod(), 1e-12);
    const core::Matrix37 Jv = J.topRows<3>();
    PseudoInverse<3> out3;
    damped_pseudo_inverse<3>(Jv, {}, out3);
    EXPECT_NEAR(out3.manipulability, Eigen::JacobiSVD<Eigen::MatrixXd>(Jv).singularValues().prod(), 1e-12);
  }
}

TEST(PseudoInverse, StaysBoundedAtAndNearSingularities) {
  const RobotModel model = testing::shipped_robot();
  const DampingPolicy policy{1e-3, 0.05};
  // q = 0: arm straight down, elbow extended — the position Jacobian loses rank.
  for (double elbow : {0.0, 1e-6, 1e-3, 1e-2}) {
    Vector7 q = Vector7::Zero();
    q[3] = elbow;
    const core::Matrix37 Jv = jacobian_at(model, q).topRows<3>();
    PseudoInverse<3> out;
    damped_pseudo_inverse<3>(Jv, policy, out);
    ASSERT_TRUE(out.J_pinv.allFinite()) << "elbow " << elbow;
    EXPECT_GT(out.damping, 0.0);
    // ‖Jᵀ (J Jᵀ + λ² I)⁻¹‖ = max σ / (σ² + λ²) ≤ 1 / (2λ).
    EXPECT_LE(spectral_norm(out.J_pinv), 1.0 / (2.0 * out.damping) + 1e-9) << "elbow " << elbow;
    // The damped inverse itself, against a pivoting LU's.
    const core::Matrix3 A = Jv * Jv.transpose() + out.damping * out.damping * core::Matrix3::Identity();
    EXPECT_LT((out.A_inv - A.fullPivLu().inverse()).norm(), 1e-9 * A.fullPivLu().inverse().norm()) << "elbow " << elbow;
  }
  // A Jacobian with a zero row (rank 5) is handled too.
  Matrix67 J = jacobian_at(model, Vector7::Constant(0.5));
  J.row(2).setZero();
  PseudoInverse<6> out;
  damped_pseudo_inverse<6>(J, policy, out);
  EXPECT_EQ(out.manipulability, 0.0);
  EXPECT_DOUBLE_EQ(out.damping, policy.max_damping);
  EXPECT_TRUE(out.J_pinv.allFinite());
}

TEST(PseudoInverse, DampingFadesOutContinuouslyAtTheThreshold) {
  const RobotModel model = testing::shipped_robot();
  Vector7 q = Vector7::Zero();
  q[1] = 0.5;
  double previous_w = -1.0;
  double previous_lambda = 1.0;
  for (double elbow = 0.0; elbow < 1.0; elbow += 0.01) {
    q[3] = elbow;
    PseudoInverse<3> out;
    const DampingPolicy policy{0.01, 0.05};
    damped_pseudo_inverse<3>(jacobian_at(model, q).topRows<3>(), policy, out);
    EXPECT_NEAR(out.damping,
                out.manipulability < policy.manipulability_threshold
                    ? policy.max_damping * (1.0 - out.manipulability / policy.manipulability_threshold)
                    : 0.0,
                1e-15);
    if (out.manipulability > previous_w) {
      EXPECT_LE(out.damping, previous_lambda + 1e-15);  // more dexterous, less damping
    }
    previous_w = out.manipulability;
    previous_lambda = out.damping;
  }
  EXPECT_EQ(previous_lambda, 0.0);  // well away from the singularity it is the exact inverse
}

}  // namespace
}  // namespace exoservo::kinematics
