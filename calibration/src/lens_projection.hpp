// The pinhole projection through either lens on Ceres's Jets: vision::CameraModel::project,
// written once more as a template because Ceres differentiates it (tests/calibration checks the
// two agree to 1e-9 px, for both lenses).
#pragma once

#include <ceres/rotation.h>

#include <cmath>

namespace exoservo::calibration {

/// intrinsics: fx fy cx cy k1 k2 p1 p2 k3 k4 (radial–tangential: k1 k2 p1 p2 k3, k4 unused;
/// fisheye: θ_d = θ (1 + k1 θ² + k2 θ⁴ + k3 θ⁶ + k4 θ⁸), p1 p2 unused); pose: angle-axis (3)
/// then translation (3), target → camera; X: a point in the target frame. Writes the distorted
/// pixel to uv.
template <typename T>
void project_lens(const T* intrinsics, const T* pose, const double* X, bool fisheye, T* uv) {
  using std::atan;
  using std::sqrt;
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
  const T& k3 = intrinsics[8];
  const T r2 = x * x + y * y;
  T xd;
  T yd;
  if (fisheye) {
    const T& k4 = intrinsics[9];
    if (r2 < T(1e-24)) {  // on the axis: no distortion (and no derivative of √r² to take)
      xd = x;
      yd = y;
    } else {
      const T r = sqrt(r2);
      const T theta = atan(r);
      const T t2 = theta * theta;
      const T scale = theta * (T(1.0) + t2 * (k1 + t2 * (k2 + t2 * (k3 + t2 * k4)))) / r;
      xd = x * scale;
      yd = y * scale;
    }
  } else {
    const T& p1 = intrinsics[6];
    const T& p2 = intrinsics[7];
    const T radial = T(1.0) + r2 * (k1 + r2 * (k2 + r2 * k3));
    xd = x * radial + T(2.0) * p1 * x * y + p2 * (r2 + T(2.0) * x * x);
    yd = y * radial + p1 * (r2 + T(2.0) * y * y) + T(2.0) * p2 * x * y;
  }
  uv[0] = fx * xd + cx;
  uv[1] = fy * yd + cy;
}

/// One detected point's reprojection residual (detected − projected), px.
struct ReprojectionResidual {
  double X[3];
  double u;
  double v;
  bool fisheye;

  template <typename T>
  bool operator()(const T* intrinsics, const T* pose, T* residual) const {
    T uv[2];
    project_lens(intrinsics, pose, X, fisheye, uv);
    residual[0] = T(u) - uv[0];
    residual[1] = T(v) - uv[1];
    return true;
  }
};

}  // namespace exoservo::calibration
