// The joint observer's gain and its bookkeeping; tests/sim/joint_observer_test.cpp scores it on
// the MuJoCo plant.
#include <gtest/gtest.h>

#include <cmath>

#include "exoservo/adaptive/joint_observer.hpp"
#include "exoservo/core/error.hpp"
#include "exoservo/kinematics/dynamics.hpp"
#include "models.hpp"

namespace exoservo::adaptive {
namespace {

// The error dynamics F = (I − L C) A of the current-estimate observer, from the gain alone: its
// characteristic polynomial z³ − tr F z² + c₂ z − det F must be (z − p)³, p = exp(−ω T). The
// coefficients are computed here from F's entries (trace, principal minors, determinant), not by
// the Ackermann formula the observer uses.
TEST(JointObserver, PlacesTheErrorPolesWhereTheBandwidthSays) {
  for (double hz : {2.0, 8.0, 30.0, 150.0}) {
    const double T = 0.0005;
    const JointObserver observer(T, {hz, Vector7::Zero()});
    const Vector3 L = observer.gain();
    Eigen::Matrix3d A;
    A << 1, T, T * T / 2, 0, 1, T, 0, 0, 1;
    Eigen::Matrix3d LC = Eigen::Matrix3d::Zero();
    LC.col(0) = L;
    const Eigen::Matrix3d F = (Eigen::Matrix3d::Identity() - LC) * A;
    const double p = std::exp(-2.0 * core::kPi * hz * T);
    const double c2 = F(0, 0) * F(1, 1) - F(0, 1) * F(1, 0) + F(0, 0) * F(2, 2) - F(0, 2) * F(2, 0) +
                      F(1, 1) * F(2, 2) - F(1, 2) * F(2, 1);
    EXPECT_NEAR(F.trace(), 3 * p, 1e-9) << hz;
    EXPECT_NEAR(c2, 3 * p * p, 1e-9) << hz;
    EXPECT_NEAR(F.determinant(), p * p * p, 1e-9) << hz;
    // ... and L is the closed form of that placement (worked out by hand from F's coefficients).
    const double q = 1.0 - p;
    EXPECT_NEAR(L[0], 1.0 - p * p * p, 1e-12) << hz;
    EXPECT_NEAR(L[1], 3.0 * q * q * (1.0 + p) / (2.0 * T), 1e-9 * L[1]) << hz;
    EXPECT_NEAR(L[2], q * q * q / (T * T), 1e-9 * L[2]) << hz;
  }
}

// On a double integrator it knows (a = the model's acceleration, d = 0), fed exact positions, the
// observer's velocity is the truth to rounding; an unknown constant acceleration it learns as d.
TEST(JointObserver, RecoversTheVelocityAndAnUnknownAccelerationOfAKnownModel) {
  const double T = 0.0005;
  JointObserver observer(T, {20.0, Vector7::Zero()});
  const kinematics::RobotModel model = testing::shipped_robot();
  kinematics::Frames frames;
  const Vector7 d_true = (Vector7() << 0.5, -1.0, 2.0, 0.0, 0.3, -0.2, 1.0).finished();
  Vector7 q = Vector7::Constant(0.4);
  Vector7 dq = Vector7::Zero();
  observer.reset(0.0, q);
  for (int k = 1; k <= 4000; ++k) {  // 2 s
    kinematics::forward_kinematics(model, q, frames);
    const Vector7 tau = Vector7::Constant(std::sin(k * T));
    observer.drive(kinematics::mass_matrix(model, frames),
                   kinematics::inverse_dynamics(model, frames, observer.velocity(), Vector7::Zero()), tau);
    // The plant: the model's acceleration under the same torque plus d, exactly integrated over T.
    const Vector7 a = kinematics::forward_dynamics(model, frames, dq, tau) + d_true;
    q += T * dq + 0.5 * T * T * a;
    dq += T * a;
    observer.update(k * T, q, true);
  }
  // Both left as small as the model's own change of a over a tick allows.
  EXPECT_LT((observer.disturbance() - d_true).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_LT((observer.velocity() - dq).cwiseAbs().maxCoeff(), 1e-5);
}

TEST(JointObserver, AStaleOrNonFiniteReadingIsNotAMeasurement) {
  const double T = 0.0005;
  JointObserver observer(T, {8.0, Vector7::Zero()});
  observer.reset(0.0, Vector7::Zero());
  observer.update(T, Vector7::Constant(0.01), true);  // a step: the correction moves the velocity
  const Vector7 v = observer.velocity();
  EXPECT_GT(v.norm(), 0.0);
  const Vector7 predicted = v + T * observer.acceleration();  // the prediction over one more tick
  JointObserver repeated = observer;
  repeated.update(2 * T, Vector7::Constant(0.5), false);  // not fresh: predicted, not corrected
  EXPECT_LT((repeated.velocity() - predicted).cwiseAbs().maxCoeff(), 1e-15);
  Vector7 nan = Vector7::Zero();
  nan[2] = std::nan("");
  observer.update(2 * T, nan, true);
  EXPECT_TRUE(observer.velocity().allFinite());
  EXPECT_LT((observer.velocity() - predicted).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(JointObserver, RefusesABandwidthItCannotPlaceAtThisTickAndANegativeModel) {
  EXPECT_THROW(JointObserver(0.0005, {0.0, Vector7::Zero()}), InputError);
  EXPECT_THROW(JointObserver(0.0005, {400.0, Vector7::Zero()}), InputError);  // ω T > 1
  EXPECT_THROW(JointObserver(0.0005, {8.0, Vector7::Constant(-1.0)}), InputError);
  EXPECT_THROW(JointObserver(0.0005, {8.0, Vector7::Zero(), Vector7::Constant(-0.1), 0.02}), InputError);
  EXPECT_THROW(JointObserver(0.0005, {8.0, Vector7::Zero(), Vector7::Constant(0.1), 0.0}), InputError);
}

}  // namespace
}  // namespace exoservo::adaptive
