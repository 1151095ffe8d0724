// The eye-to-hand model the extrinsics solve and the calibration plan share: the solved vector's
// layout and one tag's corner reprojection under it.
#pragma once

#include <ceres/rotation.h>

#include <array>

#include "exoservo/calibration/extrinsics.hpp"
#include "exoservo/kinematics/forward_kinematics.hpp"
#include "exoservo/kinematics/regressor.hpp"
#include "pose_vector.hpp"

namespace exoservo::calibration {

using core::Isometry3;
using core::Vector3;

// The solved vector: T_cam_base (angle-axis, translation), T_tool_bundle (the same), then the
// kinematic corrections Δd_e, Δd_w and the seven joint offsets.
constexpr int kParams = 21;
constexpr int kCamera = 0;
constexpr int kBundle = 6;
constexpr int kDe = 12;
constexpr int kDw = 13;
constexpr int kOffset0 = 14;
using Params = std::array<double, kParams>;

// Everything one residual needs that does not change during the solve.
struct Setup {
  const kinematics::RobotModel* nominal = nullptr;
  const vision::CameraModel* camera = nullptr;
  kinematics::ChainLengths lengths;
};

inline Isometry3 base_tool(const Setup& s, const double* x, const core::Vector7& q) {
  kinematics::ChainLengths lengths = s.lengths;
  lengths.d[kinematics::kUpperArmJoint - 1] += x[kDe];
  lengths.d[kinematics::kForearmJoint - 1] += x[kDw];
  core::Vector7 q_offset = q;
  for (int j = 0; j < core::kDof; ++j) {
    q_offset[j] += x[kOffset0 + j];
  }
  kinematics::Frames frames;
  kinematics::forward_kinematics(*s.nominal, lengths, q_offset, frames);
  return frames.T_base_tool;
}

// One tag in one frame: its four corners' reprojection errors (detected − projected), px.
// Differentiated numerically: the forward kinematics is not templated on Ceres's Jets, and one
// pass costs half a microsecond.
struct TagResidual {
  const Setup* setup;
  core::Vector7 q;
  Isometry3 T_bundle_tag;
  std::array<Vector3, 4> corners_tag;
  std::array<core::Vector2, 4> detected;

  bool operator()(const double* x, double* residual) const {
    const Isometry3 T_cam_tag = pose_of(x + kCamera) * base_tool(*setup, x, q) * pose_of(x + kBundle) * T_bundle_tag;
    for (int k = 0; k < 4; ++k) {
      const Vector3 p = T_cam_tag * corners_tag[static_cast<std::size_t>(k)];
      if (!(p.z() > 1e-3)) {
        return false;
      }
      const core::Vector2 uv = setup->camera->project(p);
      residual[2 * k] = detected[static_cast<std::size_t>(k)].x() - uv.x();
      residual[2 * k + 1] = detected[static_cast<std::size_t>(k)].y() - uv.y();
    }
    return true;
  }
};

}  // namespace exoservo::calibration
