// Joint-space reference trajectories through via points.
//  - kCubic: a C² cubic spline through the via points with zero velocity at both ends; each via
//    point is passed with the velocity that makes acceleration continuous (Craig, Introduction to
//    Robotics, §7.3, cited by Rahman et al. §IV for the exercise references).
//  - kQuintic: minimum-jerk quintic segments, rest to rest (zero velocity and acceleration at every
//    via point), so velocity and acceleration are continuous at the joins as well.
// Timing: segment durations follow the largest excursion and are then scaled uniformly so the
// peak speed equals the requested one (uniform time scaling divides all velocities by the same
// factor; the peak is found by dense sampling). For joints "speed" is the largest |q̇_j|; for a
// Cartesian path it is the Euclidean norm of the velocity.
#pragma once

#include <utility>
#include <limits>
#include <vector>

#include "exoservo/core/types.hpp"

namespace exoservo::control {

using core::Vector7;

enum class Profile { kCubic, kQuintic };

/// How the peak speed is measured: the largest component (joints) or the vector's length (a path).
enum class SpeedNorm { kMaxComponent, kEuclidean };

template <int N>
struct PathSample {
  using Vector = Eigen::Matrix<double, N, 1>;
  Vector q = Vector::Zero();    ///< position (rad for joints, m for a Cartesian path)
  Vector dq = Vector::Zero();   ///< velocity
  Vector ddq = Vector::Zero();  ///< acceleration
};

/// A point the trajectory passes through, with an optional rest there.
template <int N>
struct PathPoint {
  Eigen::Matrix<double, N, 1> q = Eigen::Matrix<double, N, 1>::Zero();
  double dwell = 0.0;  ///< s held at this point (forces zero velocity there)
};

template <int N>
class PolynomialTrajectory {
 public:
  using Vector = Eigen::Matrix<double, N, 1>;

  /// From `start` through `via` (at least one), with the given peak speed (> 0). Quintic (rest to
  /// rest) moves also keep their peak acceleration within `max_acceleration` (a move too short to
  /// reach the peak speed within it takes longer instead); the cubic spline ignores it. Throws
  /// InputError on a non-positive speed or acceleration, a non-finite point or an empty path.
  PolynomialTrajectory(const Vector& start, const std::vector<PathPoint<N>>& via, double max_speed, Profile profile,
                       SpeedNorm norm = SpeedNorm::kMaxComponent,
                       double max_acceleration = std::numeric_limits<double>::infinity());

  double duration() const noexcept { return duration_; }
  /// Reference at time t (s); before 0 and after the end it holds the end points. Real-time safe.
  PathSample<N> sample(double t) const noexcept;
  /// Peak speed over the trajectory (dense sampling), in the trajectory's speed norm.
  double peak_speed() const;
  /// The moves (segments that are not rests) as [start, end] times, s.
  std::vector<std::pair<double, double>> moves() const;

 private:
  struct Segment {
    double t0 = 0.0;
    double length = 0.0;
    bool rest = false;
    Eigen::Matrix<double, N, 6> coefficients;  // q(τ) = Σ c_k τ^k, τ = t − t0
  };
  void build(const Vector& start, const std::vector<PathPoint<N>>& via, const std::vector<double>& lengths,
             Profile profile);
  double speed(const Vector& v) const noexcept;
  std::vector<Segment> segments_;
  double duration_ = 0.0;
  SpeedNorm norm_;
};

extern template class PolynomialTrajectory<3>;
extern template class PolynomialTrajectory<core::kDof>;

using JointTrajectory = PolynomialTrajectory<core::kDof>;
using TrajectorySample = PathSample<core::kDof>;
using ViaPoint = PathPoint<core::kDof>;
using CartesianPath = PolynomialTrajectory<3>;

}  // namespace exoservo::control
