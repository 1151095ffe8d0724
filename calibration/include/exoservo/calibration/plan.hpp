// The calibration plan (issue 12): arm poses that make the extrinsic and kinematic parameters
// observable, chosen greedily on the log-determinant of their information matrix, inside the
// patient's workspace, each with cuff tags facing the camera. Written as a joint-space exercise
// that dwells at each pose; recorded, it is a calibration dataset.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "exoservo/core/types.hpp"
#include "exoservo/kinematics/robot_model.hpp"
#include "exoservo/vision/camera_model.hpp"
#include "exoservo/vision/tag_bundle.hpp"

namespace exoservo::calibration {

struct PlanOptions {
  int poses = 20;
  std::uint64_t seed = 1;
  int candidates = 3000;            ///< random postures considered
  double workspace_fraction = 0.6;  ///< of each joint's range, about its middle
  double margin_deg = 6.0;          ///< kept inside each limit (exercises keep 5°)
  double min_facing = 0.5;          ///< cos of the largest angle between a seen tag and the line of sight
  int edge_px = 20;                 ///< a tag's corners this far inside the image
  /// A posture is a candidate only if the nominal model's gravity torque there (with its average
  /// arm) is within this fraction of every joint's rating: the rest is for the moves between
  /// dwells, the feedback, and a subject heavier than the model's arm. 1: within the ratings.
  double torque_fraction = 0.7;
};

struct CalibrationPlan {
  std::vector<core::Vector7> poses;  ///< in visiting order from the rest posture
  double log_det = 0.0;              ///< of the information matrix (parameters in mm and mrad)
  double weakest_sigma_ratio = 0.0;  ///< 1/√(smallest eigenvalue): σ of the weakest direction per px of noise
  int candidates_visible = 0;
  int candidates_too_heavy = 0;  ///< of PlanOptions::candidates: the arm's weight there asks too much of a joint
};

/// Throws InputError when fewer than `poses` candidates see a tag (the camera does not see the
/// cuff from this workspace), or when poses < 6.
CalibrationPlan plan_calibration(const kinematics::RobotModel& nominal, const vision::CameraModel& camera,
                                 const vision::TagBundle& bundle, const core::Isometry3& T_cam_base,
                                 const core::Vector7& rest, const PlanOptions& options);

/// The plan as a joint-space exercise file (config/exercises' format), named `name`: minimum jerk
/// from dwell to dwell at `max_velocity_deg_s`, its acceleration bounded by kPlanMaxAcceleration.
/// The plan's peak acceleration, °/s²: a cubic move starts with a step in acceleration, which
/// with the arm held out asked the shoulder for more than its rating (docs/calibration.md).
inline constexpr double kPlanMaxAccelerationDegS2 = 100.0;

std::string plan_exercise_yaml(const CalibrationPlan& plan, const kinematics::RobotModel& model, const core::Vector7& rest,
                               const std::string& name, double dwell_s, double max_velocity_deg_s);

}  // namespace exoservo::calibration
