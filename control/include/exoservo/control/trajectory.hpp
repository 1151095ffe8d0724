// Joint-space reference trajectories through via points.
//  - kCubic: a C² cubic spline through the via points with zero velocity at both ends; each via
//    point is passed with the velocity that makes acceleration continuous (Craig, Introduction to
//    Robotics, §7.3, cited by Rahman et al. §IV for the exercise references).
//  - kQuintic: minimum-jerk quintic segments, rest to rest (zero velocity and acceleration at every
//    via point), so velocity and acceleration are continuous at the joins as well.
// Timing: segment durations follow the largest joint excursion and are then scaled uniformly so
// the peak joint speed equals the requested one exactly (uniform time scaling divides all
// velocities by the same factor).
#pragma once

#include <vector>

#include "exoservo/core/types.hpp"

namespace exoservo::control {

using core::Vector7;

enum class Profile { kCubic, kQuintic };

struct TrajectorySample {
  Vector7 q = Vector7::Zero();
  Vector7 dq = Vector7::Zero();
  Vector7 ddq = Vector7::Zero();
};

/// A point the trajectory passes through, with an optional rest there.
struct ViaPoint {
  Vector7 q = Vector7::Zero();  ///< rad
  double dwell = 0.0;           ///< s held at this point (forces zero velocity there)
};

class JointTrajectory {
 public:
  /// From `start` through `via` (at least one), with the given peak joint speed (rad/s, > 0).
  /// Throws InputError on a non-positive speed, non-finite posture or an empty path.
  JointTrajectory(const Vector7& start, const std::vector<ViaPoint>& via, double max_speed, Profile profile);

  double duration() const noexcept { return duration_; }
  /// Reference at time t (s); before 0 and after the end it holds the end postures. Real-time safe.
  TrajectorySample sample(double t) const noexcept;
  /// Peak |q̇_j| over the trajectory, found by dense sampling (rad/s).
  double peak_speed() const;

 private:
  struct Segment {
    double t0 = 0.0;
    double length = 0.0;
    Eigen::Matrix<double, core::kDof, 6> coefficients;  // q(τ) = Σ c_k τ^k, τ = t − t0
  };
  void build(const Vector7& start, const std::vector<ViaPoint>& via, const std::vector<double>& lengths,
             Profile profile);
  std::vector<Segment> segments_;
  double duration_ = 0.0;
};

}  // namespace exoservo::control
