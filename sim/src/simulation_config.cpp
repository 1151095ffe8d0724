#include "exoservo/sim/simulation_config.hpp"

#include "exoservo/core/config_node.hpp"
#include "exoservo/core/error.hpp"
#include "exoservo/session/config_paths.hpp"

namespace exoservo::sim {

using core::ConfigNode;

CameraMode parse_camera_mode(const std::string& option, const std::string& text) {
  if (text == "rendered" || text == "sim") {
    return CameraMode::kRendered;
  }
  if (text == "ideal") {
    return CameraMode::kIdeal;
  }
  if (text == "off") {
    return CameraMode::kOff;
  }
  throw InputError(option + ": expected sim (rendered), ideal or off, got '" + text + "'");
}

SimulationConfig load_simulation_config(const std::string& session_file) {
  const ConfigNode root = ConfigNode::load_file(session_file);
  SimulationConfig c;
  c.plant = parse_plant_config(root.at("plant"));
  const ConfigNode camera = root.at("camera");
  const ConfigNode mode = camera.at("mode");
  try {
    c.camera_mode = parse_camera_mode("camera.mode", mode.as_string());
  } catch (const InputError&) {
    mode.fail("expected rendered, ideal or off");
  }
  c.simulated_camera_file = session::resolve_config_file("vision", camera.at("simulated").as_string());
  const ConfigNode simulated = ConfigNode::load_file(c.simulated_camera_file);
  simulated.allow_only({"simulated_camera"});
  c.simulated_camera = vision::parse_simulated_camera_config(simulated.at("simulated_camera"));
  if (const std::optional<ConfigNode> blackouts = camera.find("blackouts_s")) {
    for (std::size_t i = 0; i < blackouts->size(); ++i) {
      const std::vector<double> w = (*blackouts)[i].as_doubles(2);
      if (!(w[0] >= 0.0 && w[1] > w[0])) {
        (*blackouts)[i].fail("expected [start, end] in seconds with 0 <= start < end");
      }
      c.blackouts.emplace_back(w[0], w[1]);
    }
  }
  c.uncertainty = parse_uncertainty(root.at("uncertainty"));
  return c;
}

}  // namespace exoservo::sim
