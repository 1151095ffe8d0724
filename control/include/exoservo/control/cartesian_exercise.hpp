// A Cartesian exercise (seed 001 §4.1's reaching task, activities of daily living): the hand goes
// from where it starts through targets and back, on minimum-jerk segments with dwell at the
// targets. Targets are offsets from the starting hand position in the base frame (the patient's
// frame, as a therapist thinks); the loop maps the path into the camera frame once, through the
// calibrated camera-to-base transform (DESIGN.md; issue 5, Frames).
#pragma once

#include <string>
#include <vector>

#include "exoservo/control/task_space.hpp"
#include "exoservo/control/trajectory.hpp"
#include "exoservo/kinematics/robot_model.hpp"

namespace exoservo::control {

struct CartesianTarget {
  std::string name;
  core::Vector3 offset = core::Vector3::Zero();  ///< from the starting hand position, base frame, m
};

struct CartesianExercise {
  std::string name;
  std::string description;
  std::string source;
  CartesianTask task = CartesianTask::kPosition;
  Vector7 rest = Vector7::Zero();  ///< the posture it starts in, rad
  double max_speed = 0.1;          ///< peak hand speed, m/s
  double dwell = 1.0;              ///< s at each target
  int repetitions = 1;
  std::vector<CartesianTarget> targets;
};

/// The space an exercise file's task lives in (its `space:` key, joint or cartesian); anything
/// else is a ConfigError naming the file and the line.
TaskSpace exercise_space(const std::string& path);

/// Reads and validates a Cartesian exercise file; the whole path must be reachable from the rest
/// posture with every joint 5° inside its workspace (checked by following it with the nominal
/// model), else a ConfigError names the target and the joint.
CartesianExercise load_cartesian_exercise(const std::string& path, const kinematics::RobotModel& model);

/// The path of offsets: 0 → targets × repetitions → 0 (base frame, m; peak speed max_speed).
CartesianPath cartesian_path(const CartesianExercise& exercise);

struct ReachabilityReport {
  bool reachable = true;
  double t = 0.0;          ///< first time it failed, s into the path
  int joint = -1;          ///< the joint that left the workspace (0-based), −1: position not reached
  double value = 0.0;      ///< its angle, rad (or the position error, m)
  double max_error = 0.0;  ///< largest position error along the path, m
  Vector7 final_q = Vector7::Zero();
};

/// Follows the path with damped least squares (and the rest posture in the null space), 10 ms
/// steps, from `rest`, holding the start orientation as well in the pose task; reports the first
/// joint to come within 5° of a limit, or the path missed by more than 2 mm (or 1°).
ReachabilityReport check_reachable(const CartesianExercise& exercise, const kinematics::RobotModel& model);

}  // namespace exoservo::control
