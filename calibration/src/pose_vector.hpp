// What the calibration's solves share: a pose as six numbers (angle-axis, then translation, as
// Ceres optimises it) and numbers in messages.
#pragma once

#include <ceres/rotation.h>

#include <cstdio>
#include <string>

#include "exoservo/core/types.hpp"

namespace exoservo::calibration {

/// The rigid transform of six numbers: angle-axis (rad), translation (m).
inline core::Isometry3 pose_of(const double* p) {
  double R[9];
  ceres::AngleAxisToRotationMatrix(p, ceres::ColumnMajorAdapter3x3(R));
  core::Isometry3 T = core::Isometry3::Identity();
  T.linear() = Eigen::Map<const Eigen::Matrix3d>(R);
  T.translation() = core::Vector3(p[3], p[4], p[5]);
  return T;
}

/// The six numbers of a rigid transform.
inline void set_pose(const core::Isometry3& T, double* p) {
  const Eigen::Matrix3d R = T.linear();
  ceres::RotationMatrixToAngleAxis(ceres::ColumnMajorAdapter3x3(R.data()), p);
  p[3] = T.translation().x();
  p[4] = T.translation().y();
  p[5] = T.translation().z();
}

/// `v` with `decimals` decimals.
inline std::string format_number(double v, int decimals) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace exoservo::calibration
