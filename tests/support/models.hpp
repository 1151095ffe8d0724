// Models the tests run on: the shipped ETS-MARSE file, and the same with a subject's arm attached
// (full, non-diagonal inertia on more links, heavier distal links).
#pragma once

#include <string>

#include "exoservo/kinematics/anthropometrics.hpp"
#include "exoservo/kinematics/robot_file.hpp"

namespace exoservo::testing {

inline std::string shipped_robot_file() { return std::string(EXOSERVO_SOURCE_DIR) + "/config/robots/ets-marse.yaml"; }

/// config/<category>/<name>.yaml in the source tree.
inline std::string shipped_file(const std::string& category, const std::string& name) {
  return std::string(EXOSERVO_SOURCE_DIR) + "/config/" + category + "/" + name + ".yaml";
}

/// Writes `text` to a fresh file in the test temp folder and returns its path.
std::string write_temp_file(const std::string& stem, const std::string& text);

inline kinematics::RobotModel shipped_robot() { return kinematics::load_robot_model(shipped_robot_file()); }

/// The shipped robot wearing subject s1 of seed 001 (177 cm, 83 kg).
inline kinematics::RobotModel robot_with_subject() {
  return kinematics::with_subject_arm(shipped_robot(), kinematics::arm_segments(1.77, 83.0));
}

}  // namespace exoservo::testing
