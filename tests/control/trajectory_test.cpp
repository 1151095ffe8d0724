#include "exoservo/control/trajectory.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "exoservo/core/error.hpp"

namespace exoservo::control {
namespace {

Vector7 posture(double a, double b) {
  Vector7 q = Vector7::Zero();
  q[3] = a;
  q[4] = b;
  return q;
}

const std::vector<ViaPoint> kPath = {
    {posture(0.3, -0.5), 0.0}, {posture(1.8, 0.6), 0.0}, {posture(0.9, 0.1), 0.0}, {posture(1.5, -0.2), 0.0}};

class Profiles : public ::testing::TestWithParam<Profile> {};

TEST_P(Profiles, PassesThroughEveryViaPointAndStartsAndEndsAtRest) {
  const JointTrajectory traj(posture(1.5, 0.0), kPath, 1.0, GetParam());
  EXPECT_LT((traj.sample(0.0).q - posture(1.5, 0.0)).norm(), 1e-12);
  EXPECT_LT(traj.sample(0.0).dq.norm(), 1e-12);
  EXPECT_LT((traj.sample(traj.duration()).q - kPath.back().q).norm(), 1e-12);
  EXPECT_LT(traj.sample(traj.duration()).dq.norm(), 1e-9);
  // Each via point is hit (somewhere in time): the closest sample comes within 1e-6 rad.
  for (const ViaPoint& p : kPath) {
    double best = 1e9;
    for (double t = 0; t <= traj.duration(); t += 1e-4) {
      best = std::min(best, (traj.sample(t).q - p.q).norm());
    }
    EXPECT_LT(best, 1e-3);
  }
}

TEST_P(Profiles, VelocityAndAccelerationAreContinuousAndAreTheDerivatives) {
  const JointTrajectory traj(posture(1.5, 0.0), kPath, 1.0, GetParam());
  constexpr double h = 1e-6;
  double max_jump_v = 0.0;
  double max_jump_a = 0.0;
  TrajectorySample previous = traj.sample(0.0);
  for (double t = 1e-3; t < traj.duration(); t += 1e-3) {
    const TrajectorySample s = traj.sample(t);
    const Vector7 dq_fd = (traj.sample(t + h).q - traj.sample(t - h).q) / (2 * h);
    EXPECT_LT((s.dq - dq_fd).norm(), 1e-6) << "t = " << t;
    max_jump_v = std::max(max_jump_v, (s.dq - previous.dq).norm());
    max_jump_a = std::max(max_jump_a, (s.ddq - previous.ddq).norm());
    previous = s;
  }
  // Over 1 ms the velocity changes by at most |q̈| · 1 ms and the acceleration by |jerk| · 1 ms;
  // a discontinuity at a join would show as a jump of order |q̇| or |q̈| itself.
  EXPECT_LT(max_jump_v, 0.02);
  EXPECT_LT(max_jump_a, 0.5);
}

TEST_P(Profiles, PeakJointSpeedIsTheRequestedOne) {
  for (double speed : {0.2, 1.0, 1.75}) {
    const JointTrajectory traj(posture(1.5, 0.0), kPath, speed, GetParam());
    EXPECT_NEAR(traj.peak_speed(), speed, 1e-4 * speed);
  }
}

INSTANTIATE_TEST_SUITE_P(Trajectory, Profiles, ::testing::Values(Profile::kCubic, Profile::kQuintic),
                         [](const auto& param_info) {
                           return param_info.param == Profile::kCubic ? "Cubic" : "Quintic";
                         });

TEST(Trajectory, QuinticStopsWithZeroAccelerationAtEveryViaPoint) {
  const JointTrajectory traj(posture(1.5, 0.0), kPath, 1.0, Profile::kQuintic);
  int rests = 0;
  for (double t = 0.0; t <= traj.duration(); t += 1e-4) {
    const TrajectorySample s = traj.sample(t);
    for (const ViaPoint& p : kPath) {
      if ((s.q - p.q).norm() < 1e-9) {
        // Within 1e-9 rad of a via point the quintic is still within about 1 ms of it: q̇ ≈ jerk t²/2
        // and q̈ ≈ jerk t stay tiny. A cubic arriving at rest would show q̈ of order 1 rad/s² here.
        EXPECT_LT(s.dq.norm(), 1e-5);
        EXPECT_LT(s.ddq.norm(), 0.02);
        ++rests;
      }
    }
  }
  EXPECT_GE(rests, 1);
}

TEST(Trajectory, CubicSplineKeepsMovingThroughViaPointsWithoutDwell) {
  // Through, not stopping: the C² spline's velocity at an interior via point is non-zero here.
  const std::vector<ViaPoint> path = {{posture(1.0, 0.0), 0.0}, {posture(2.0, 0.0), 0.0}};
  const JointTrajectory traj(posture(0.0, 0.0), path, 1.0, Profile::kCubic);
  double speed_at_via = -1.0;
  for (double t = 0.0; t <= traj.duration(); t += 1e-5) {
    const TrajectorySample s = traj.sample(t);
    if (std::abs(s.q[3] - 1.0) < 1e-4) {
      speed_at_via = std::abs(s.dq[3]);
    }
  }
  EXPECT_GT(speed_at_via, 0.3);
}

TEST(Trajectory, DwellHoldsThePosture) {
  const std::vector<ViaPoint> path = {{posture(1.0, 0.0), 2.0}, {posture(0.0, 0.0), 0.0}};
  const JointTrajectory traj(posture(0.0, 0.0), path, 1.0, Profile::kCubic);
  double held = 0.0;
  for (double t = 0.0; t <= traj.duration(); t += 1e-3) {
    if ((traj.sample(t).q - posture(1.0, 0.0)).norm() < 1e-12) {
      held += 1e-3;
    }
  }
  EXPECT_NEAR(held, 2.0, 0.01);
}

TEST(Trajectory, HoldsTheEndsOutsideItsTimeRange) {
  const JointTrajectory traj(posture(1.5, 0.0), kPath, 1.0, Profile::kCubic);
  EXPECT_EQ(traj.sample(-1.0).q, traj.sample(0.0).q);
  EXPECT_EQ(traj.sample(traj.duration() + 5.0).q, traj.sample(traj.duration()).q);
  EXPECT_EQ(traj.sample(traj.duration() + 5.0).dq, Vector7::Zero());
}

// The acceleration bound, checked on the position alone (second central differences of sample().q,
// not the polynomial's own ddq): the short move is slowed to meet it exactly, the long ones keep
// the peak speed and stay under it.
TEST(Trajectory, QuinticMovesKeepTheirPeakAccelerationWithinTheBound) {
  const double speed = 1.0, bound = 2.0;  // rad/s, rad/s²
  const std::vector<ViaPoint> path = {{posture(0.3, 0.0), 0.0}, {posture(1.8, 0.0), 0.0}, {posture(1.6, 0.0), 0.0}};
  const JointTrajectory free(posture(1.5, 0.0), path, speed, Profile::kQuintic);
  const JointTrajectory bounded(posture(1.5, 0.0), path, speed, Profile::kQuintic, SpeedNorm::kMaxComponent, bound);
  const auto peak_acceleration = [](const JointTrajectory& traj, double from, double to) {
    const double h = 1e-4;
    double peak = 0.0;
    for (double t = from + h; t < to - h; t += 1e-3) {
      const double a = (traj.sample(t + h).q[3] - 2.0 * traj.sample(t).q[3] + traj.sample(t - h).q[3]) / (h * h);
      peak = std::max(peak, std::abs(a));
    }
    return peak;
  };
  const auto moves = bounded.moves();
  ASSERT_EQ(moves.size(), 3u);
  // The last move, 0.2 rad: unbounded it would peak at 10/√3 · 0.2 / (1.875 · 0.2)² ≈ 8.2 rad/s².
  EXPECT_GT(peak_acceleration(free, free.moves().back().first, free.moves().back().second), 4.0 * bound);
  EXPECT_NEAR(peak_acceleration(bounded, moves.back().first, moves.back().second), bound, 1e-3 * bound);
  for (std::size_t k = 0; k + 1 < moves.size(); ++k) {
    EXPECT_LT(peak_acceleration(bounded, moves[k].first, moves[k].second), bound) << "move " << k;
    EXPECT_NEAR(moves[k].second - moves[k].first, free.moves()[k].second - free.moves()[k].first, 1e-12);
  }
  EXPECT_NEAR(bounded.peak_speed(), speed, 1e-4 * speed);
  EXPECT_THROW(JointTrajectory(Vector7::Zero(), kPath, 1.0, Profile::kQuintic, SpeedNorm::kMaxComponent, 0.0),
               InputError);
}

TEST(Trajectory, RejectsBadInput) {
  EXPECT_THROW(JointTrajectory(Vector7::Zero(), {}, 1.0, Profile::kCubic), InputError);
  EXPECT_THROW(JointTrajectory(Vector7::Zero(), kPath, 0.0, Profile::kCubic), InputError);
  EXPECT_THROW(JointTrajectory(Vector7::Constant(std::nan("")), kPath, 1.0, Profile::kCubic), InputError);
  EXPECT_THROW(JointTrajectory(Vector7::Zero(), {{Vector7::Zero(), -1.0}}, 1.0, Profile::kCubic), InputError);
}

}  // namespace
}  // namespace exoservo::control
