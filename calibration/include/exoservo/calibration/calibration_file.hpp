// The calibration file (YAML, `schema: exoservo.calibration/1`, docs/calibration.md): where the
// camera is (T_base_cam), how the cuff sits on the tool (T_tool_bundle), the arm's kinematic
// corrections, which intrinsics it was solved with, its residuals and date. `sim`, `replay` and
// the live run take it with --calibration; a file with T_base_cam alone (what a dataset's
// meta.yaml keeps) reads as a calibration without corrections.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "exoservo/core/types.hpp"
#include "exoservo/kinematics/robot_model.hpp"
#include "exoservo/vision/camera_model.hpp"

namespace exoservo::calibration {

struct ExtrinsicsResult;

struct CalibrationFile {
  core::Isometry3 T_base_cam = core::Isometry3::Identity();
  core::Isometry3 T_tool_bundle = core::Isometry3::Identity();
  bool kinematics = false;  ///< the corrections below were solved (else they are zero)
  double d_e_correction_m = 0.0;
  double d_w_correction_m = 0.0;
  core::Vector7 joint_offsets_rad = core::Vector7::Zero();
  std::vector<std::string> held;  ///< parameters the data could not determine (held at nominal)
  std::string intrinsics;         ///< the intrinsics file the corners were projected with
  /// Those intrinsics themselves: the lens the placement is right for. `sim`, `replay` and `run`
  /// track with it unless --intrinsics says otherwise.
  std::optional<vision::CameraModel> camera;
  std::string dataset;            ///< what it was solved from
  std::string robot;              ///< the robot model's name it was solved for ("" in older files)
  std::string created;            ///< ISO 8601, UTC
  double rms_px = 0.0;
  double holdout_rms_px = 0.0;
  int frames = 0;
  int dwells = 0;
};

/// The file's contents from a solve.
CalibrationFile calibration_from(const ExtrinsicsResult& result, const vision::CameraModel& camera,
                                 const std::string& intrinsics, const std::string& dataset, const std::string& created);

/// ConfigError naming `path` when the file was solved for another robot than `robot` (a file
/// without a `robot:` key, from before it was written, is taken as it is).
void check_robot(const CalibrationFile& calibration, const kinematics::RobotModel& robot, const std::string& path);

/// The YAML text (every number exact).
std::string calibration_yaml(const CalibrationFile& calibration);

/// Reads either form; an unknown key, a wrong count, a non-rigid transform or an unknown schema is
/// a ConfigError naming the file, line and key.
CalibrationFile load_calibration_file(const std::string& path);

/// `model` with the corrections applied: d_3 += Δd_e, d_5 += Δd_w, each theta_offset += its
/// offset, and the cuff's mounting folded into the tool frame (T_link7_tool · T_tool_bundle).
kinematics::RobotModel apply_corrections(const kinematics::RobotModel& model, const CalibrationFile& calibration);

}  // namespace exoservo::calibration
