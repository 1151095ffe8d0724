#include "exoservo/kinematics/anthropometrics.hpp"

#include <gtest/gtest.h>

#include "exoservo/core/error.hpp"
#include "exoservo/kinematics/dynamics.hpp"
#include "models.hpp"

namespace exoservo::kinematics {
namespace {

TEST(Anthropometrics, SubjectOneOfSeed001GetsWintersSegments) {
  // 177 cm, 83 kg (seed 001, Subject-1).
  const ArmSegments arm = arm_segments(1.77, 83.0);
  EXPECT_NEAR(arm.upper_arm.mass, 0.028 * 83.0, 1e-12);
  EXPECT_NEAR(arm.forearm.mass, 0.016 * 83.0, 1e-12);
  EXPECT_NEAR(arm.hand.mass, 0.006 * 83.0, 1e-12);
  EXPECT_NEAR(arm.upper_arm.length, 0.186 * 1.77, 1e-12);
  EXPECT_NEAR(arm.forearm.length, 0.146 * 1.77, 1e-12);
  EXPECT_NEAR(arm.hand.length, 0.108 * 1.77, 1e-12);
  EXPECT_NEAR(arm.upper_arm.com_from_proximal, 0.436 * arm.upper_arm.length, 1e-12);
  EXPECT_NEAR(arm.forearm.gyration_transverse, 0.303 * arm.forearm.length, 1e-12);
  // The long-axis radius is smaller than the transverse one for every limb segment.
  EXPECT_LT(arm.upper_arm.gyration_axial, arm.upper_arm.gyration_transverse);
  EXPECT_LT(arm.forearm.gyration_axial, arm.forearm.gyration_transverse);
  EXPECT_LT(arm.hand.gyration_axial, arm.hand.gyration_transverse);
}

TEST(Anthropometrics, ImplausibleSubjectsAreRejected) {
  EXPECT_THROW(arm_segments(0.5, 70.0), InputError);
  EXPECT_THROW(arm_segments(1.7, 500.0), InputError);
  EXPECT_THROW(arm_segments(std::numeric_limits<double>::quiet_NaN(), 70.0), InputError);
}

TEST(Anthropometrics, SegmentsRideOnTheLinksThatMoveThem) {
  const RobotModel bare = testing::shipped_robot();
  const ArmSegments arm = arm_segments(1.77, 83.0);
  const RobotModel worn = with_subject_arm(bare, arm);
  EXPECT_NEAR(worn.joints[2].link.mass, arm.upper_arm.mass, 1e-12);  // link 3 is massless on its own
  EXPECT_NEAR(worn.joints[4].link.mass, arm.forearm.mass, 1e-12);    // so is link 5
  EXPECT_NEAR(worn.joints[6].link.mass, bare.joints[6].link.mass + arm.hand.mass, 1e-12);
  // Upper-arm centre: 43.6 % of the segment from the shoulder, which sits at −d_e on z3.
  EXPECT_NEAR(worn.joints[2].link.com.z(), -0.25 + arm.upper_arm.com_from_proximal, 1e-12);
  EXPECT_NEAR(worn.joints[4].link.com.z(), -0.267 + arm.forearm.com_from_proximal, 1e-12);
}

TEST(Anthropometrics, AHeavierSubjectNeedsMoreShoulderTorque) {
  const RobotModel bare = testing::shipped_robot();
  Vector7 q = Vector7::Zero();
  q[1] = core::deg_to_rad(90);  // upper arm horizontal
  q[3] = core::deg_to_rad(30);
  Frames f;
  forward_kinematics(bare, q, f);
  const double light = gravity_torque(with_subject_arm(bare, arm_segments(1.70, 57.0)), f)[1];
  const double heavy = gravity_torque(with_subject_arm(bare, arm_segments(1.70, 93.0)), f)[1];
  const double none = gravity_torque(bare, f)[1];
  EXPECT_GT(std::abs(light), std::abs(none));
  EXPECT_GT(std::abs(heavy), std::abs(light));
}

}  // namespace
}  // namespace exoservo::kinematics
