// The simulator's sections of a session file: how the plant differs from the model (`plant:`),
// the uncertainty drawn per seed (`uncertainty:`), and the simulated camera (`camera:`'s mode,
// its rendering and timing file, the blackouts). The loop's sections and the camera's files are
// session's (session/session_file.hpp), which checks the file's keys.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "exoservo/sim/camera_rig.hpp"
#include "exoservo/sim/plant_config.hpp"
#include "exoservo/sim/uncertainty.hpp"
#include "exoservo/vision/simulated_camera.hpp"

namespace exoservo::sim {

struct SimulationConfig {
  PlantConfig plant;
  KinematicUncertainty uncertainty;
  CameraMode camera_mode = CameraMode::kOff;
  std::string simulated_camera_file;
  vision::SimulatedCameraConfig simulated_camera;
  std::vector<std::pair<double, double>> blackouts;  ///< camera.blackouts_s
};

/// "rendered" (or "sim"), "ideal" or "off"; InputError naming `option` otherwise.
CameraMode parse_camera_mode(const std::string& option, const std::string& text);

SimulationConfig load_simulation_config(const std::string& session_file);

}  // namespace exoservo::sim
