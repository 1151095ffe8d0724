// Eye-to-hand extrinsics (issue 12): a camera fixed in the room sees the tags on the cuff while the
// arm dwells at planned poses. Solved: T_cam_base and T_tool_bundle and, with `kinematics`, the
// arm's identifiable kinematic corrections — upper-arm and forearm lengths (d_3 = d_e, d_5 = d_w)
// and the joint offsets. Started from OpenCV's robot-world/hand-eye solution on one PnP pose per
// dwell, refined with Ceres on every frame's tag-corner reprojection error under a Huber loss.
// A parameter the data cannot determine is named, held at its nominal value and warned about.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "exoservo/core/types.hpp"
#include "exoservo/kinematics/robot_model.hpp"
#include "exoservo/vision/camera_model.hpp"
#include "exoservo/vision/tag_bundle.hpp"

namespace exoservo::calibration {

/// One tag seen in one frame: its id and its four corners (distorted pixels, the detector's order).
struct SeenTag {
  int id = 0;
  std::array<core::Vector2, 4> corners;
};

/// One frame: the encoders' joint angles when it was captured, the tags, and which dwell it
/// belongs to (frames of one dwell share a pose; the hold-out keeps dwells whole).
struct ExtrinsicsFrame {
  std::string name;
  core::Vector7 q = core::Vector7::Zero();
  std::vector<SeenTag> tags;
  int dwell = 0;
};

struct ExtrinsicsOptions {
  bool kinematics = false;        ///< also solve the kinematic corrections
  double huber_px = 1.0;          ///< robust loss scale on each corner's residual
  double holdout_fraction = 0.2;  ///< of the dwells, left out of the hold-out fit
  /// A direction of the (column-scaled) information matrix weaker than this fraction of the
  /// strongest is not determined by the data.
  double identifiability_tolerance = 1e-6;
};

struct EstimatedParameter {
  std::string name;  ///< e.g. "T_cam_base.tx", "d_e", "joint 1 offset"
  std::string unit;  ///< "m", "rad"
  double nominal = 0.0;
  double value = 0.0;
  double sigma = 0.0;       ///< one standard deviation; 0 when held
  bool determined = true;   ///< false: held at nominal, the data cannot tell it
};

struct ExtrinsicsResult {
  core::Isometry3 T_cam_base = core::Isometry3::Identity();
  core::Isometry3 T_tool_bundle = core::Isometry3::Identity();
  double d_e_correction = 0.0;  ///< m, added to d_3
  double d_w_correction = 0.0;  ///< m, added to d_5
  core::Vector7 joint_offsets = core::Vector7::Zero();  ///< rad, added to each theta_offset
  std::vector<EstimatedParameter> parameters;
  std::vector<std::string> warnings;  ///< one per undetermined parameter, and other cautions
  std::vector<double> singular_values;  ///< of the column-scaled Jacobian, largest first
  double rms_px = 0.0;                  ///< over every corner, the final fit
  std::vector<double> frame_rms_px;     ///< per frame, in order
  double holdout_rms_px = 0.0;          ///< the held-out dwells under the fit without them
  int holdout_dwells = 0;
  int frames = 0;
  int corners = 0;
  int dwells = 0;
};

/// Throws InputError when there are too few dwells (fewer than 4), when frames see no bundle
/// tag, or when the motion cannot determine the extrinsics (naming what and why: all dwells at
/// one orientation, pure translation, one joint moving).
ExtrinsicsResult calibrate_extrinsics(const kinematics::RobotModel& nominal, const vision::CameraModel& camera,
                                      const vision::TagBundle& bundle, const std::vector<ExtrinsicsFrame>& frames,
                                      const ExtrinsicsOptions& options);

}  // namespace exoservo::calibration
