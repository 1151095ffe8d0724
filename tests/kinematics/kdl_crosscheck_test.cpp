// exoservo against Orocos KDL on the same chain: independent implementations must agree to 1e-9.
#include <gtest/gtest.h>

#include "exoservo/kinematics/dynamics.hpp"
#include "exoservo/kinematics/jacobian.hpp"
#include "kdl_reference.hpp"
#include "models.hpp"
#include "random_state.hpp"

namespace exoservo::kinematics {
namespace {

using testing::RandomState;

constexpr double kTolerance = 1e-9;

class KdlCrossCheck : public ::testing::TestWithParam<bool> {
 protected:
  RobotModel model_ = GetParam() ? testing::robot_with_subject() : testing::shipped_robot();
  testing::KdlReference kdl_{model_};
  RandomState rnd_{31};
};

TEST_P(KdlCrossCheck, PosesJacobiansAndDynamicsAgree) {
  for (int trial = 0; trial < 100; ++trial) {
    const Vector7 q = rnd_.configuration(model_);
    const Vector7 dq = rnd_.vector(2.0);
    Frames f;
    forward_kinematics(model_, q, f);
    EXPECT_LT((f.T_base_tool.matrix() - kdl_.tool_pose(q).matrix()).cwiseAbs().maxCoeff(), kTolerance);
    EXPECT_LT((tool_jacobian(f) - kdl_.jacobian(q)).cwiseAbs().maxCoeff(), kTolerance);
    EXPECT_LT((tool_jacobian_derivative(f, dq) - kdl_.jacobian_derivative(q, dq)).cwiseAbs().maxCoeff(), kTolerance);
    EXPECT_LT((mass_matrix(model_, f) - kdl_.mass_matrix(q)).cwiseAbs().maxCoeff(), kTolerance);
    EXPECT_LT((coriolis_torque(model_, f, dq) - kdl_.coriolis(q, dq)).cwiseAbs().maxCoeff(), kTolerance);
    EXPECT_LT((gravity_torque(model_, f) - kdl_.gravity(q)).cwiseAbs().maxCoeff(), kTolerance);
  }
}

TEST_P(KdlCrossCheck, TheComparisonIsNotVacuous) {
  // Values of ordinary size, so agreement to 1e-9 means something.
  const Vector7 q = rnd_.configuration(model_);
  EXPECT_GT(kdl_.mass_matrix(q).norm(), 0.05);
  EXPECT_GT(kdl_.gravity(q).norm(), 1.0);
  EXPECT_GT(kdl_.coriolis(q, Vector7::Constant(1.0)).norm(), 0.01);
}

INSTANTIATE_TEST_SUITE_P(Models, KdlCrossCheck, ::testing::Values(false, true),
                         [](const auto& param_info) { return param_info.param ? "WithSubject" : "BareExoskeleton"; });

}  // namespace
}  // namespace exoservo::kinematics
