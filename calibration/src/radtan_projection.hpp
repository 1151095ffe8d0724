// The pinhole + radial–tangential projection on Ceres's Jets: vision::CameraModel::project,
// written once more as a template because Ceres differentiates it (tests/calibration checks the
// two agree to 1e-9 px).
#pragma once

#include <ceres/rotation.h>

namespace exoservo::calibration {

/// intrinsics: fx fy cx cy k1 k2 p1 p2 k3; pose: angle-axis (3) then translation (3), target →
/// camera; X: a point in the target frame. Writes the distorted pixel to uv.
template <typename T>
void project_radtan(const T* intrinsics, const T* pose, const double* X, T* uv) {
  const T point[3] = {T(X[0]), T(X[1]), T(X[2])};
  T p[3];
  ceres::AngleAxisRotatePoint(pose, point, p);
  p[0] += pose[3];
  p[1] += pose[4];
  p[2] += pose[5];
  const T x = p[0] / p[2];
  const T y = p[1] / p[2];
  const T& fx = intrinsics[0];
  const T& fy = intrinsics[1];
  const T& cx = intrinsics[2];
  const T& cy = intrinsics[3];
  const T& k1 = intrinsics[4];
  const T& k2 = intrinsics[5];
  const T& p1 = intrinsics[6];
  const T& p2 = intrinsics[7];
  const T& k3 = intrinsics[8];
  const T r2 = x * x + y * y;
  const T radial = T(1.0) + r2 * (k1 + r2 * (k2 + r2 * k3));
  const T xd = x * radial + T(2.0) * p1 * x * y + p2 * (r2 + T(2.0) * x * x);
  const T yd = y * radial + p1 * (r2 + T(2.0) * y * y) + T(2.0) * p2 * x * y;
  uv[0] = fx * xd + cx;
  uv[1] = fy * yd + cy;
}

/// One detected point's reprojection residual (detected − projected), px.
struct ReprojectionResidual {
  double X[3];
  double u;
  double v;

  template <typename T>
  bool operator()(const T* intrinsics, const T* pose, T* residual) const {
    T uv[2];
    project_radtan(intrinsics, pose, X, uv);
    residual[0] = T(u) - uv[0];
    residual[1] = T(v) - uv[1];
    return true;
  }
};

}  // namespace exoservo::calibration
