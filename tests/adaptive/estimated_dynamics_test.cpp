// EstimatedKinematics' per-tick dynamics (M̄ and C̄ q̇ + Ḡ, shared by the law and the joint
// observer's drive): whatever the order of calls, each is that of the last evaluate()'s joints and
// the velocity asked, as computing it afresh gives. (The dynamics' own correctness is tested
// against MuJoCo in tests/kinematics; what is tested here is the cache.)
#include <gtest/gtest.h>

#include "exoservo/adaptive/estimated_kinematics.hpp"
#include "exoservo/kinematics/dynamics.hpp"
#include "models.hpp"

namespace exoservo::adaptive {
namespace {

using core::Vector7;

TEST(EstimatedKinematics, TheSharedDynamicsAreThoseOfTheLastJointsAndTheVelocityAsked) {
  const kinematics::RobotModel model = testing::shipped_robot();
  EstimatedKinematics estimate(model, core::Isometry3::Identity());
  const Vector7 q1 = (Vector7() << 0.5, 0.3, 0.0, 1.5, 0.0, -0.1, 0.0).finished();
  const Vector7 q2 = (Vector7() << 0.2, 0.6, 0.1, 1.0, 0.2, 0.1, -0.1).finished();
  const Vector7 dq1 = Vector7::Constant(0.3);
  const Vector7 dq2 = -Vector7::Constant(0.7);
  const auto direct_bias = [&](const Vector7& dq) {
    return kinematics::inverse_dynamics(model, estimate.frames(), dq, Vector7::Zero());
  };
  for (const Vector7& q : {q1, q2, q1}) {
    estimate.evaluate(q);
    EXPECT_EQ(estimate.mass_matrix(), kinematics::mass_matrix(model, estimate.frames()));
    EXPECT_EQ(estimate.bias(dq1), direct_bias(dq1));
    EXPECT_EQ(estimate.bias(dq2), direct_bias(dq2));  // another velocity: computed again
    EXPECT_EQ(estimate.bias(dq1), direct_bias(dq1));
    EXPECT_EQ(estimate.mass_matrix(), kinematics::mass_matrix(model, estimate.frames()));
  }
  // Another γ̂ moves the links: the next evaluate()'s dynamics follow it.
  estimate.evaluate(q1);
  const core::Matrix7 before = estimate.mass_matrix();
  kinematics::Vector5 gamma = estimate.gamma();
  gamma[0] += 0.02;
  estimate.set_gamma(gamma);
  estimate.evaluate(q1);
  EXPECT_EQ(estimate.mass_matrix(), kinematics::mass_matrix(model, estimate.frames()));
  EXPECT_NE(estimate.mass_matrix(), before);
  EXPECT_EQ(estimate.bias(dq1), direct_bias(dq1));
}

}  // namespace
}  // namespace exoservo::adaptive
