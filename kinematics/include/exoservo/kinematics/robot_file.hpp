// Loading the arm model from a YAML robot file (config/robots/ets-marse.yaml documents the format).
#pragma once

#include <string>

#include "exoservo/kinematics/robot_model.hpp"

namespace exoservo::core {
class ConfigNode;
}

namespace exoservo::kinematics {

/// Reads and validates a robot file. Throws ConfigError naming the file, line, key and value on an
/// unknown key, a missing field, a wrong type or a value out of range.
RobotModel load_robot_model(const std::string& path);

/// The same from an already parsed document (its file name is used in messages).
RobotModel parse_robot_model(const core::ConfigNode& root);

}  // namespace exoservo::kinematics
