#include "exoservo/session/session_file.hpp"

#include "exoservo/core/config_node.hpp"
#include "exoservo/core/error.hpp"
#include "exoservo/session/config_paths.hpp"
#include "exoservo/vision/camera_file.hpp"

namespace exoservo::session {

using core::ConfigNode;

SessionFile load_session_file(const std::string& path) {
  const ConfigNode root = ConfigNode::load_file(path);
  root.allow_only({"loop", "plant", "nominal", "supervisor", "camera", "uncertainty", "fusion", "cartesian"});
  SessionFile file;
  file.path = path;
  file.loop = control::parse_loop_config(root);
  const ConfigNode node = root.at("camera");
  // mode, simulated and blackouts_s are the simulator's (sim::load_simulation_config).
  node.allow_only({"mode", "intrinsics", "bundle", "simulated", "detector", "position_m", "look_at_m", "image_up_m",
                   "blackouts_s"});
  CameraFiles& c = file.camera;
  c.intrinsics_file = resolve_config_file("cameras", node.at("intrinsics").as_string());
  c.bundle_file = resolve_config_file("bundles", node.at("bundle").as_string());
  c.detector_file = resolve_config_file("vision", node.at("detector").as_string());
  c.intrinsics = vision::load_camera(c.intrinsics_file);
  c.bundle = vision::load_bundle(c.bundle_file);
  c.detector = vision::load_detector_config(c.detector_file);
  const ConfigNode position = node.at("position_m");
  try {
    c.T_base_cam =
        vision::look_at(position.as_vector3(), node.at("look_at_m").as_vector3(), node.at("image_up_m").as_vector3());
  } catch (const InputError& e) {
    position.fail(e.what());
  }
  return file;
}

}  // namespace exoservo::session
