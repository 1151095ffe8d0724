// The robot's firmware (robotsim/robot_firmware.hpp): torque passes within the ratings, a hold
// carries the arm where it began, and a brake keeps the motors holding until the brakes have had
// their engagement time, then sends nothing.
#include "exoservo/robotsim/robot_firmware.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "exoservo/kinematics/dynamics.hpp"
#include "models.hpp"

namespace exoservo::robotsim {
namespace {

using core::Vector7;

constexpr double kEngage = 0.02;  // s, sim::PlantConfig's default

core::RobotState state_at(double t, const Vector7& q) {
  core::RobotState s;
  s.t = t;
  s.q = q;
  return s;
}

class Firmware : public ::testing::Test {
 protected:
  kinematics::RobotModel model_ = testing::robot_with_subject();
  Vector7 q0_ = (Vector7() << 0.5, 0.6, 0.0, 1.4, 0.0, 0.0, 0.0).finished();
  Vector7 weight(const Vector7& q) const {
    kinematics::Frames f;
    kinematics::forward_kinematics(model_, q, f);
    return kinematics::gravity_torque(model_, f);
  }
};

TEST_F(Firmware, PowersUpBrakedAndSendsNothing) {
  RobotFirmware fw(model_, q0_, kEngage);
  EXPECT_TRUE(fw.brake_engaged());
  EXPECT_EQ(fw.torque({robotlink::CommandMode::kBrake, {}}, state_at(0.0, q0_)), Vector7::Zero());
  EXPECT_FALSE(fw.mode_changed());
}

TEST_F(Firmware, TorquePassesWithinTheDriveRatings) {
  RobotFirmware fw(model_, q0_, kEngage);
  Vector7 tau;
  tau << 100, -100, 1, -1, 0.5, 50, -50;
  const Vector7 out = fw.torque({robotlink::CommandMode::kTorque, tau}, state_at(0.0, q0_));
  EXPECT_TRUE(fw.mode_changed());
  EXPECT_FALSE(fw.brake_engaged());
  for (int j = 0; j < core::kDof; ++j) {
    const double limit = model_.joints[static_cast<std::size_t>(j)].limits.max_torque;
    EXPECT_DOUBLE_EQ(out[j], std::clamp(tau[j], -limit, limit)) << j;
  }
}

TEST_F(Firmware, ABrakeHoldsWithTheMotorsUntilTheBrakesHaveEngaged) {
  RobotFirmware fw(model_, q0_, kEngage);
  fw.torque({robotlink::CommandMode::kTorque, Vector7::Constant(1.0)}, state_at(0.0, q0_));
  // The brake is called at t = 1 s with the arm at q_b; it then sags by 0.01 rad on every joint.
  const Vector7 q_b = q0_;
  const Vector7 sagged = q_b - Vector7::Constant(0.01);
  const Vector7 first = fw.torque({robotlink::CommandMode::kBrake, {}}, state_at(1.0, q_b));
  EXPECT_TRUE(fw.mode_changed());
  EXPECT_TRUE(fw.brake_engaged());  // the brakes are called at once
  EXPECT_LT((first - weight(q_b)).cwiseAbs().maxCoeff(), 1e-9);
  // Still engaging: the hold pushes back toward where the brake began (200 N·m/rad, as the loop's).
  const Vector7 engaging = fw.torque({robotlink::CommandMode::kBrake, {}}, state_at(1.0 + 0.5 * kEngage, sagged));
  EXPECT_LT((engaging - (weight(sagged) + Vector7::Constant(200.0 * 0.01))).cwiseAbs().maxCoeff(), 1e-9);
  // Engaged: the brakes hold the arm, the motors send nothing.
  EXPECT_EQ(fw.torque({robotlink::CommandMode::kBrake, {}}, state_at(1.0 + kEngage, sagged)), Vector7::Zero());
}

TEST_F(Firmware, AHoldCarriesTheArmWhereItBegan) {
  RobotFirmware fw(model_, q0_, kEngage);
  fw.torque({robotlink::CommandMode::kHold, {}}, state_at(0.0, q0_));
  core::RobotState s = state_at(5.0, q0_ + Vector7::Constant(0.005));
  s.dq = Vector7::Constant(0.05);
  const Vector7 tau = fw.torque({robotlink::CommandMode::kHold, {}}, s);  // within every rating
  EXPECT_FALSE(fw.brake_engaged());
  EXPECT_LT((tau - (weight(s.q) - Vector7::Constant(200.0 * 0.005 + 20.0 * 0.05))).cwiseAbs().maxCoeff(), 1e-9);
}

}  // namespace
}  // namespace exoservo::robotsim
