// Controller files (config/controllers/<name>.yaml): which law and its gains.
#pragma once

#include <memory>
#include <string>

#include "exoservo/control/adaptive_tde_controller.hpp"
#include "exoservo/control/controller.hpp"

namespace exoservo::core {
class ConfigNode;
}

namespace exoservo::control {

/// Builds the controller a file describes. Gains are range-checked; an unknown key, a missing gain
/// or a negative value is a ConfigError naming the file, key and value.
std::unique_ptr<JointController> load_controller(const std::string& path, const NominalModel& nominal);
std::unique_ptr<JointController> parse_controller(const core::ConfigNode& root, const NominalModel& nominal);

/// Whether a controller file holds a joint-space law (pid, ctc, smc) or a Cartesian one
/// (adaptive-tde); throws ConfigError on an unknown law.
bool is_cartesian_controller(const std::string& path);

/// An adaptive-tde controller file: its name, gains and the adaptation bounds (fractions of the
/// nominal lengths, metres around the nominal tool offset).
struct AdaptiveTdeFile {
  std::string name;
  AdaptiveTdeGains gains;
  double length_bound_fraction = 0.3;
  double tool_bound_m = 0.05;
};
AdaptiveTdeFile load_adaptive_tde_file(const std::string& path);

/// The controller's configuration for an exercise: the file's gains, γ̂'s bounds around the
/// nominal kinematics, the exercise's task and rest posture (the null-space target), the robot
/// file's rotor inertia, and the camera calibration the loop believes.
AdaptiveTdeConfig adaptive_tde_config(const AdaptiveTdeFile& file, const NominalModel& nominal,
                                      const kinematics::RobotModel& robot, const CartesianExercise& exercise,
                                      const Isometry3& T_cam_base, double dt);

}  // namespace exoservo::control
