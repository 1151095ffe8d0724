#include "exoservo/kinematics/swivel_angle.hpp"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>

#include "exoservo/kinematics/jacobian.hpp"
#include "models.hpp"

namespace exoservo::kinematics {
namespace {

const Vector3 kDown(0.0, 0.0, 9.81);  // the shipped model's gravity: +z0 is down

TEST(SwivelAngle, IsTheElbowsRotationAboutTheShoulderToWristLineFromHangingBelowIt) {
  const Vector3 shoulder(0.1, 0.2, 0.3);
  const Vector3 wrist = shoulder + Vector3(0.5, 0.0, 0.0);  // a horizontal line along x
  for (const double angle : {0.0, 0.3, -0.3, 1.5, -2.0, 3.1}) {
    // Hanging below the line (+z), turned by `angle` about +x, anywhere along the line.
    const Vector3 elbow = shoulder + Vector3(0.2, -0.12 * std::sin(angle), 0.12 * std::cos(angle));
    EXPECT_NEAR(swivel_angle(shoulder, elbow, wrist, kDown), angle, 1e-12) << angle;
    const Vector3 along = elbow + Vector3(0.05, 0.0, 0.0);
    EXPECT_NEAR(swivel_angle(shoulder, along, wrist, kDown), angle, 1e-12) << angle;
  }
  // The line need not be horizontal: tilted 40° down, the reference is still gravity's side.
  const Vector3 tilted_wrist = shoulder + 0.5 * Vector3(std::cos(0.7), 0.0, std::sin(0.7));
  const Vector3 below =
      shoulder + 0.2 * (tilted_wrist - shoulder) + Vector3(-0.1 * std::sin(0.7), 0.0, 0.1 * std::cos(0.7));
  EXPECT_NEAR(swivel_angle(shoulder, below, tilted_wrist, kDown), 0.0, 1e-12);
}

TEST(SwivelAngle, IsZeroWhereItIsUndefined) {
  const Vector3 shoulder = Vector3::Zero();
  // The arm straight: the elbow on the line.
  EXPECT_EQ(swivel_angle(shoulder, Vector3(0.25, 0.0, 0.0), Vector3(0.5, 0.0, 0.0), kDown), 0.0);
  // The line along gravity (arm hanging, elbow bent forward): no vertical plane through it.
  EXPECT_EQ(swivel_angle(shoulder, Vector3(0.1, 0.0, 0.25), Vector3(0.0, 0.0, 0.45), kDown), 0.0);
}

// The redundancy of the pose task is the elbow turning about the shoulder–wrist line: a joint
// motion that leaves the hand's pose where it is must change the swivel angle and nothing else
// about the elbow (it stays on its circle).
TEST(SwivelAngle, ASelfMotionOfTheArmTurnsItAndLeavesTheHandAndTheElbowsCircle) {
  const RobotModel model = testing::shipped_robot();
  Vector7 q = core::deg_to_rad(1.0) * (Vector7() << 30, 30, 0, 90, 0, -5, 0).finished();
  Frames f;
  forward_kinematics(model, q, f);
  const Isometry3 hand_start = f.T_base_tool;
  const double psi_start = swivel_angle(f, kDown);
  const auto elbow_radius = [](const Frames& fr) {
    const Vector3 u = (fr.o_base[4] - fr.o_base[0]).normalized();
    const Vector3 b = fr.o_base[2] - fr.o_base[0];
    return (b - b.dot(u) * u).norm();
  };
  const double radius_start = elbow_radius(f);
  Vector7 direction = Vector7::Zero();
  for (int step = 0; step < 1000; ++step) {
    const Eigen::JacobiSVD<core::Matrix67> svd(tool_jacobian(f), Eigen::ComputeFullV);
    Vector7 v = svd.matrixV().col(6);  // the Jacobian's null space
    if (v.dot(direction) < 0.0) {
      v = -v;  // keep turning the same way
    }
    direction = v;
    q += 0.001 * v;
    forward_kinematics(model, q, f);
  }
  EXPECT_GT(std::abs(swivel_angle(f, kDown) - psi_start), core::deg_to_rad(15.0));
  EXPECT_LT((f.T_base_tool.translation() - hand_start.translation()).norm(), 1e-3);
  EXPECT_LT(Eigen::AngleAxisd(f.T_base_tool.linear() * hand_start.linear().transpose()).angle(), 1e-3);
  EXPECT_NEAR(elbow_radius(f), radius_start, 1e-3);
}

TEST(SwivelAngle, TheRestPostureOfTheExercisesHasTheElbowBelowTheLineAndShoulderRotationTurnsIt) {
  const RobotModel model = testing::shipped_robot();
  const auto at = [&model](double q3_deg) {
    Frames f;
    forward_kinematics(model, core::deg_to_rad(1.0) * (Vector7() << 30, 30, q3_deg, 90, 0, -5, 0).finished(), f);
    return swivel_angle(f, kDown);
  };
  EXPECT_NEAR(at(0.0), 0.0, 1e-9);
  EXPECT_GT(std::abs(at(10.0)), core::deg_to_rad(1.0));
  EXPECT_LT(at(10.0) * at(-10.0), 0.0);  // opposite ways
}

}  // namespace
}  // namespace exoservo::kinematics
