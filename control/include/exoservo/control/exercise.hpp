// A passive-therapy exercise: a rest posture, the postures to visit, speed, repetitions.
// One YAML file each in config/exercises/ (the files document the format).
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "exoservo/control/trajectory.hpp"
#include "exoservo/kinematics/robot_model.hpp"

namespace exoservo::core {
class ConfigNode;
}

namespace exoservo::control {

/// Exercises keep this far inside the joint workspace (Table 2) at every instant.
inline constexpr double kExerciseMarginDeg = 5.0;

struct Exercise {
  std::string name;
  std::string description;
  std::string source;  ///< file it came from
  Profile profile = Profile::kCubic;
  double max_speed = 0.0;  ///< peak joint speed, rad/s
  /// Peak joint acceleration of a quintic exercise's moves, rad/s² (infinite: none).
  double max_acceleration = std::numeric_limits<double>::infinity();
  int repetitions = 1;
  double dwell = 0.0;              ///< s at each waypoint
  Vector7 rest = Vector7::Zero();  ///< start and end posture, rad
  std::vector<Vector7> waypoints;  ///< one repetition, rad
  /// A calibration plan (exoservo calibrate plan): the simulation runs it on the arm and camera as
  /// they really are (the session's uncertainty), as a therapy exercise is not.
  bool calibration = false;
};

/// Reads and validates an exercise file against the robot's joint names and workspace. Every
/// posture, and the trajectory between them, must stay kExerciseMarginDeg inside the workspace;
/// a violation names the joint and the value.
Exercise load_exercise(const std::string& path, const kinematics::RobotModel& model);
Exercise parse_exercise(const core::ConfigNode& root, const kinematics::RobotModel& model);

/// Seven joint angles in degrees, each kExerciseMarginDeg inside the workspace (else a ConfigError
/// naming the joint, its value and the allowed range), as radians.
Vector7 parse_posture_deg(const core::ConfigNode& node, const kinematics::RobotModel& model);

/// rest → waypoints × repetitions → rest.
JointTrajectory exercise_trajectory(const Exercise& exercise);

/// Names of the joints that move in the exercise (indices 0..6).
std::vector<int> moving_joints(const Exercise& exercise);

}  // namespace exoservo::control
