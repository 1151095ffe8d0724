#include "exoservo/kinematics/regressor.hpp"

#include <gtest/gtest.h>

#include "exoservo/kinematics/jacobian.hpp"
#include "models.hpp"
#include "random_state.hpp"

namespace exoservo::kinematics {
namespace {

using testing::RandomState;

Vector5 random_parameters(RandomState& rnd, const Vector5& nominal) {
  Vector5 gamma;
  for (int i = 0; i < kKinematicParameters; ++i) {
    // ±50 % around nominal, plus up to 5 cm so zero tool components move too.
    gamma[i] = nominal[i] * rnd.uniform(0.5, 1.5) + rnd.uniform(-0.05, 0.05);
  }
  return gamma;
}

TEST(KinematicRegressor, ParametersOfTheShippedModelAreUpperArmForearmAndTool) {
  const Vector5 gamma = kinematic_parameters(testing::shipped_robot());
  EXPECT_EQ(gamma, (Vector5() << 0.25, 0.267, 0.075, 0.0, 0.0).finished());
}

TEST(KinematicRegressor, RegressorTimesParametersEqualsLinearVelocityForAnyParameters) {
  // Seed 001 eq. (5): J_v(q; γ) q̇ = Q(q, q̇) γ, exactly, whatever γ is.
  const RobotModel nominal = testing::shipped_robot();
  RandomState rnd(11);
  for (int trial = 0; trial < 200; ++trial) {
    const Vector7 q = rnd.configuration(nominal);
    const Vector7 dq = rnd.vector(2.0);
    const Vector5 gamma = random_parameters(rnd, kinematic_parameters(nominal));
    const RobotModel actual = with_kinematic_parameters(nominal, gamma);
    Frames f_actual;
    forward_kinematics(actual, q, f_actual);
    const Vector3 v = tool_jacobian(f_actual).topRows<3>() * dq;
    // Q depends on q and q̇ only: computing it from the *nominal* model's frames is the point.
    Frames f_nominal;
    forward_kinematics(nominal, q, f_nominal);
    const Vector3 Qgamma = velocity_regressor(f_nominal, dq) * gamma;
    EXPECT_LT((v - Qgamma).norm(), 1e-14 * (1.0 + v.norm())) << "trial " << trial;
  }
}

TEST(KinematicRegressor, PositionRegressorReproducesTheToolPosition) {
  const RobotModel nominal = testing::shipped_robot();
  RandomState rnd(12);
  for (int trial = 0; trial < 50; ++trial) {
    const Vector7 q = rnd.configuration(nominal);
    const RobotModel actual = with_kinematic_parameters(nominal, random_parameters(rnd, kinematic_parameters(nominal)));
    Frames f_nominal;
    Frames f_actual;
    forward_kinematics(nominal, q, f_nominal);
    forward_kinematics(actual, q, f_actual);
    // W and p_fixed from the nominal model, γ from the actual one: p = p_fixed + W γ exactly.
    const Vector3 p = fixed_position(nominal, f_nominal) + position_regressor(f_nominal) * kinematic_parameters(actual);
    EXPECT_LT((p - f_actual.T_base_tool.translation()).norm(), 1e-14);
    // For the ETS-MARSE the unscaled part is d_s along z1, whatever q and γ.
    EXPECT_LT((fixed_position(actual, f_actual) - Vector3(0, 0, 0.145)).norm(), 1e-14);
  }
}

TEST(KinematicRegressor, VelocityRegressorIsTheTimeDerivativeOfThePositionRegressor) {
  const RobotModel model = testing::shipped_robot();
  RandomState rnd(13);
  constexpr double h = 1e-6;
  for (int trial = 0; trial < 50; ++trial) {
    const Vector7 q = rnd.configuration(model);
    const Vector7 dq = rnd.vector(2.0);
    Frames f;
    Frames fp;
    Frames fm;
    forward_kinematics(model, q, f);
    forward_kinematics(model, q + h * dq, fp);
    forward_kinematics(model, q - h * dq, fm);
    const Matrix35 fd = (position_regressor(fp) - position_regressor(fm)) / (2 * h);
    EXPECT_LT((velocity_regressor(f, dq) - fd).norm(), 1e-8);
  }
}

TEST(KinematicRegressor, ReplacingParametersRoundTrips) {
  const RobotModel nominal = testing::shipped_robot();
  const Vector5 gamma = (Vector5() << 0.3, 0.2, 0.01, 0.02, 0.03).finished();
  EXPECT_EQ(kinematic_parameters(with_kinematic_parameters(nominal, gamma)), gamma);
}

}  // namespace
}  // namespace exoservo::kinematics
