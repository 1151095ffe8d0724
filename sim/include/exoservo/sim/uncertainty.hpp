// How the simulated arm and camera differ from what the loop believes, beyond the dynamics of
// PlantConfig: the true upper-arm and forearm lengths and tool (tag) offset within a fraction of
// nominal, the camera-to-base calibration off by a few mm and a degree or two, the camera's
// focal length slightly off. Drawn per seed. What the adaptation of seed 001 must handle.
#pragma once

#include <cstdint>

#include "exoservo/kinematics/robot_model.hpp"

namespace exoservo::core {
class ConfigNode;
}

namespace exoservo::sim {

struct KinematicUncertainty {
  double length_fraction = 0.10;     ///< true d_e, d_w within ± this of nominal (uniform, seeded)
  double tool_fraction = 0.10;       ///< true tool offset: each component ± this × its length
  double camera_rotation_deg = 1.5;  ///< calibration error, about a random axis
  double camera_translation_m = 0.005;
  double camera_scale = 0.02;  ///< true focal lengths are (1 + this) × the file's
  /// None at all: a zero draw changes nothing, bit for bit.
  static KinematicUncertainty none() noexcept { return {0.0, 0.0, 0.0, 0.0, 0.0}; }
};

/// Reads the `uncertainty:` section of a session file.
KinematicUncertainty parse_uncertainty(const core::ConfigNode& node);

/// The true robot: `model` with d_e, d_w and the tool offset perturbed.
kinematics::RobotModel perturb_kinematics(const kinematics::RobotModel& model, const KinematicUncertainty& u,
                                          std::uint64_t seed);

/// What the loop believes the camera placement is: the truth off by the calibration error.
core::Isometry3 miscalibrate(const core::Isometry3& T_base_cam, const KinematicUncertainty& u, std::uint64_t seed);

}  // namespace exoservo::sim
