// Every function meant for the control tick allocates nothing (DESIGN.md, Real-time rules):
// checked with a counting malloc, not assumed.
#include <gtest/gtest.h>

#include <vector>

#include "alloc_counter.hpp"
#include "exoservo/kinematics/dynamic_regressor.hpp"
#include "exoservo/kinematics/regressor.hpp"
#include "tick_evaluation.hpp"
#include "models.hpp"
#include "random_state.hpp"

namespace exoservo::kinematics {
namespace {

using testing::AllocationGuard;

class RealTime : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!testing::allocation_counting_available()) {
      GTEST_SKIP() << "allocation counting is unavailable in sanitizer builds";
    }
  }
  RobotModel model_ = testing::robot_with_subject();
  testing::RandomState rnd_{41};
  Vector7 q_ = rnd_.configuration(model_);
  Vector7 dq_ = rnd_.vector(1.0);
};

TEST_F(RealTime, TheCounterSeesAnAllocation) {
  AllocationGuard guard;
  std::vector<double> v(100);
  v[0] = 1.0;
  EXPECT_GE(guard.count(), 1);
  Eigen::MatrixXd dynamic(10, 10);  // Eigen's heap storage is counted too
  dynamic.setZero();
  EXPECT_GE(guard.count(), 2);
}

TEST_F(RealTime, KinematicsAllocatesNothing) {
  Frames f;
  double sink = 0.0;
  AllocationGuard guard;
  forward_kinematics(model_, q_, f);
  sink += tool_jacobian(f).sum();
  sink += point_jacobian(f, 4, Vector3(0, -0.1, 0)).sum();
  sink += tool_jacobian_derivative(f, dq_).sum();
  sink += point_jacobian_derivative(f, 4, Vector3(0, -0.1, 0), dq_).sum();
  sink += velocity_regressor(f, dq_).sum();
  sink += position_regressor(f).sum();
  sink += fixed_position(model_, f).sum();
  sink += frame_pose(f, 3).translation().sum();
  EXPECT_EQ(guard.count(), 0);
  EXPECT_TRUE(std::isfinite(sink));
}

TEST_F(RealTime, DynamicsAllocatesNothing) {
  Frames f;
  forward_kinematics(model_, q_, f);
  double sink = 0.0;
  AllocationGuard guard;
  sink += mass_matrix(model_, f).sum();
  sink += coriolis_torque(model_, f, dq_).sum();
  sink += gravity_torque(model_, f).sum();
  sink += inverse_dynamics(model_, f, dq_, dq_).sum();
  sink += forward_dynamics(model_, f, dq_, dq_).sum();
  sink += coriolis_matrix(model_, f, dq_).sum();
  sink += kinetic_energy(model_, f, dq_) + potential_energy(model_, f);
  DynamicRegressor Y;
  dynamic_regressor(f, model_.gravity, dq_, 0.5 * dq_, dq_, Y);
  sink += Y.sum();
  EXPECT_EQ(guard.count(), 0);
  EXPECT_TRUE(std::isfinite(sink));
}

TEST_F(RealTime, PseudoInverseAndTickEvaluationAllocateNothing) {
  TickEvaluation tick;
  PseudoInverse<3> pinv3;
  AllocationGuard guard;
  evaluate_tick(model_, q_, dq_, DampingPolicy{}, tick);
  damped_pseudo_inverse<3>(tick.J.topRows<3>(), DampingPolicy{}, pinv3);
  evaluate_tick(model_, Vector7::Zero(), dq_, DampingPolicy{}, tick);  // damped branch too
  EXPECT_EQ(guard.count(), 0);
  EXPECT_GT(tick.J_pinv.damping, 0.0);
  EXPECT_TRUE(pinv3.J_pinv.allFinite());
}

}  // namespace
}  // namespace exoservo::kinematics
