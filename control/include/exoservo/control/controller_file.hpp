// Controller files (config/controllers/<name>.yaml): which law and its gains.
#pragma once

#include <memory>
#include <string>

#include "exoservo/control/controller.hpp"

namespace exoservo::core {
class ConfigNode;
}

namespace exoservo::control {

/// Builds the controller a file describes. Gains are range-checked; an unknown key, a missing gain
/// or a negative value is a ConfigError naming the file, key and value.
std::unique_ptr<JointController> load_controller(const std::string& path, const NominalModel& nominal);
std::unique_ptr<JointController> parse_controller(const core::ConfigNode& root, const NominalModel& nominal);

}  // namespace exoservo::control
