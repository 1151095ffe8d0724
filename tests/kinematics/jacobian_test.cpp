#include "exoservo/kinematics/jacobian.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "models.hpp"
#include "random_state.hpp"

namespace exoservo::kinematics {
namespace {

using testing::RandomState;

constexpr double kStep = 1e-6;

// Angular velocity that takes R_minus to R_plus over 2h: the rotation vector of R_plus R_minusᵀ.
Vector3 angular_rate(const Matrix3& R_plus, const Matrix3& R_minus, double h) {
  const Eigen::AngleAxisd aa(R_plus * R_minus.transpose());
  return aa.axis() * aa.angle() / (2.0 * h);
}

Isometry3 tool_pose(const RobotModel& model, const Vector7& q) {
  Frames f;
  forward_kinematics(model, q, f);
  return f.T_base_tool;
}

TEST(ForwardKinematics, MatchesAProductOfDhTransformsBuiltWithEigen) {
  const RobotModel model = testing::shipped_robot();
  RandomState rnd(1);
  for (int trial = 0; trial < 20; ++trial) {
    const Vector7 q = rnd.configuration(model);
    Frames f;
    forward_kinematics(model, q, f);
    Isometry3 T = Isometry3::Identity();
    for (int i = 0; i < kDof; ++i) {
      const DhRow& dh = model.joints[static_cast<std::size_t>(i)].dh;
      T = T * Eigen::AngleAxisd(dh.alpha, Vector3::UnitX()) * Eigen::Translation3d(dh.a, 0, 0) *
          Eigen::AngleAxisd(q[i] + dh.theta_offset, Vector3::UnitZ()) * Eigen::Translation3d(0, 0, dh.d);
      EXPECT_TRUE(frame_pose(f, i + 1).isApprox(T, 1e-12)) << "frame " << i + 1;
    }
    EXPECT_TRUE(f.T_base_tool.isApprox(T * model.T_link7_tool, 1e-12));
  }
}

// Frames keeps the twists' sine and cosine from its last pass: filled again on another model (other
// twists, a zero of the other sign), it must hold exactly what a fresh workspace would.
TEST(ForwardKinematics, AWorkspaceFilledAgainOnAnotherModelHoldsWhatAFreshOneWould) {
  const RobotModel shipped = testing::shipped_robot();
  RobotModel twisted = shipped;
  for (std::size_t k = 0; k < twisted.joints.size(); ++k) {
    twisted.joints[k].dh.alpha += 0.003 * static_cast<double>(k + 1);
  }
  RobotModel signed_zero = shipped;
  ASSERT_EQ(signed_zero.joints[0].dh.alpha, 0.0);
  signed_zero.joints[0].dh.alpha = -0.0;
  RandomState rnd(2);
  Frames reused;
  const std::array<const RobotModel*, 6> models = {&shipped, &twisted, &shipped, &signed_zero, &shipped, &shipped};
  for (const RobotModel* model : models) {
    const Vector7 q = rnd.configuration(*model);
    forward_kinematics(*model, q, reused);
    Frames fresh;
    forward_kinematics(*model, q, fresh);
    for (std::size_t k = 0; k < static_cast<std::size_t>(kDof); ++k) {
      for (int e = 0; e < 9; ++e) {  // bitwise: a signed zero too
        EXPECT_EQ(std::signbit(reused.R_parent[k](e)), std::signbit(fresh.R_parent[k](e))) << k << " " << e;
      }
      EXPECT_EQ(reused.R_parent[k], fresh.R_parent[k]) << k;
      EXPECT_EQ(reused.R_base[k], fresh.R_base[k]) << k;
      EXPECT_EQ(reused.o_base[k], fresh.o_base[k]) << k;
    }
    EXPECT_EQ(reused.T_base_tool.matrix(), fresh.T_base_tool.matrix());
  }
}

TEST(ForwardKinematics, ArmHangsAlongPlusZ0AtZero) {
  const RobotModel model = testing::shipped_robot();
  const Vector3 p = tool_pose(model, Vector7::Zero()).translation();
  // d_s + d_e + d_w + the 7.5 cm palm offset, all along +z0 (down).
  EXPECT_NEAR((p - Vector3(0, 0, 0.145 + 0.25 + 0.267 + 0.075)).norm(), 0.0, 1e-12);
}

TEST(Jacobian, ToolJacobianMatchesFiniteDifferencesOfForwardKinematics) {
  const RobotModel model = testing::robot_with_subject();
  RandomState rnd(2);
  for (int trial = 0; trial < 50; ++trial) {
    const Vector7 q = rnd.configuration(model);
    Frames f;
    forward_kinematics(model, q, f);
    const Matrix67 J = tool_jacobian(f);
    for (int j = 0; j < kDof; ++j) {
      const Vector7 e = Vector7::Unit(j) * kStep;
      const Isometry3 plus = tool_pose(model, q + e);
      const Isometry3 minus = tool_pose(model, q - e);
      const Vector3 v = (plus.translation() - minus.translation()) / (2 * kStep);
      const Vector3 w = angular_rate(plus.linear(), minus.linear(), kStep);
      EXPECT_LT((J.block<3, 1>(0, j) - v).norm(), 1e-8) << "joint " << j + 1;
      EXPECT_LT((J.block<3, 1>(3, j) - w).norm(), 1e-8) << "joint " << j + 1;
    }
  }
}

TEST(Jacobian, PointJacobianMatchesFiniteDifferencesAndIgnoresLaterJoints) {
  const RobotModel model = testing::shipped_robot();
  RandomState rnd(3);
  const Vector3 p_link(0.03, -0.12, 0.02);
  for (int link = 1; link <= kDof; ++link) {
    const Vector7 q = rnd.configuration(model);
    Frames f;
    forward_kinematics(model, q, f);
    const Matrix67 J = point_jacobian(f, link, p_link);
    for (int j = 0; j < kDof; ++j) {
      const Vector7 e = Vector7::Unit(j) * kStep;
      Frames fp;
      Frames fm;
      forward_kinematics(model, q + e, fp);
      forward_kinematics(model, q - e, fm);
      const Vector3 v = (frame_pose(fp, link) * p_link - frame_pose(fm, link) * p_link) / (2 * kStep);
      EXPECT_LT((J.block<3, 1>(0, j) - v).norm(), 1e-8) << "link " << link << " joint " << j + 1;
      if (j >= link) {
        EXPECT_EQ(J.col(j).norm(), 0.0) << "link " << link << " joint " << j + 1;
      }
    }
  }
}

TEST(Jacobian, PointJacobianOfTheToolPointEqualsTheToolJacobian) {
  const RobotModel model = testing::shipped_robot();
  RandomState rnd(4);
  Frames f;
  forward_kinematics(model, rnd.configuration(model), f);
  EXPECT_TRUE(point_jacobian(f, kDof, model.T_link7_tool.translation()).isApprox(tool_jacobian(f), 1e-14));
}

TEST(Jacobian, DerivativeMatchesFiniteDifferencesOfTheJacobianAlongTheMotion) {
  const RobotModel model = testing::robot_with_subject();
  RandomState rnd(5);
  for (int trial = 0; trial < 50; ++trial) {
    const Vector7 q = rnd.configuration(model);
    const Vector7 dq = rnd.vector(2.0);
    Frames f;
    Frames fp;
    Frames fm;
    forward_kinematics(model, q, f);
    forward_kinematics(model, q + kStep * dq, fp);
    forward_kinematics(model, q - kStep * dq, fm);
    const Matrix67 fd = (tool_jacobian(fp) - tool_jacobian(fm)) / (2 * kStep);
    EXPECT_LT((tool_jacobian_derivative(f, dq) - fd).norm(), 1e-7);
    const Vector3 p(0.01, 0.02, -0.05);
    const Matrix67 fd_point = (point_jacobian(fp, 4, p) - point_jacobian(fm, 4, p)) / (2 * kStep);
    EXPECT_LT((point_jacobian_derivative(f, 4, p, dq) - fd_point).norm(), 1e-7);
  }
}

TEST(Jacobian, InvalidLinkGivesNaNRatherThanReadingOutOfBounds) {
  Frames f;
  forward_kinematics(testing::shipped_robot(), Vector7::Zero(), f);
  EXPECT_FALSE(point_jacobian(f, 0, Vector3::Zero()).allFinite());
  EXPECT_FALSE(point_jacobian_derivative(f, 8, Vector3::Zero(), Vector7::Zero()).allFinite());
}

}  // namespace
}  // namespace exoservo::kinematics
