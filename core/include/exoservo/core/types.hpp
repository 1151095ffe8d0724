// Vector and matrix aliases for 7-DOF work, and the plain types that cross modules.
// Fixed-size Eigen types only: the control tick must not allocate (DESIGN.md, Real-time rules).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace exoservo::core {

/// Joints of the ETS-MARSE (seed 001, Table 1). The whole code base is specialised to it.
inline constexpr int kDof = 7;

using Vector2 = Eigen::Vector2d;
using Vector3 = Eigen::Vector3d;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Vector7 = Eigen::Matrix<double, kDof, 1>;
using Matrix3 = Eigen::Matrix3d;
using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Matrix7 = Eigen::Matrix<double, kDof, kDof>;
using Matrix37 = Eigen::Matrix<double, 3, kDof>;
using Matrix67 = Eigen::Matrix<double, 6, kDof>;
using Matrix73 = Eigen::Matrix<double, kDof, 3>;
using Matrix76 = Eigen::Matrix<double, kDof, 6>;
using Isometry3 = Eigen::Isometry3d;
using Quaternion = Eigen::Quaterniond;

/// What the robot driver (or the simulated plant) reports each tick. Units: s, rad, rad/s, N·m.
struct RobotState {
  double t = 0.0;                 ///< time of the sample on the loop's clock, s
  Vector7 q = Vector7::Zero();    ///< joint positions, rad
  Vector7 dq = Vector7::Zero();   ///< joint velocities, rad/s
  Vector7 tau = Vector7::Zero();  ///< torque applied in the last tick, N·m
  /// A new sample this tick (false: the driver repeats its last one, no state having arrived):
  /// checks that compare samples over time skip a repeated one.
  bool fresh = true;
};

/// Degrees ↔ radians at the edges (config keys ending in _deg, printed tables).
inline constexpr double kPi = 3.14159265358979323846;
constexpr double deg_to_rad(double deg) noexcept { return deg * kPi / 180.0; }
constexpr double rad_to_deg(double rad) noexcept { return rad * 180.0 / kPi; }

/// True when every coefficient is finite (no NaN, no inf).
template <typename Derived>
bool all_finite(const Eigen::MatrixBase<Derived>& m) noexcept {
  return m.allFinite();
}

}  // namespace exoservo::core
