// The session file (config/sim/default.yaml documents it), as every session reads it: the loop's
// sections (control/loop_config.hpp) and the camera's files and placement. The simulator's
// sections (plant, uncertainty, the simulated camera) are read by sim alone
// (sim/simulation_config.hpp), so that neither the live run nor the replay depends on them.
#pragma once

#include <string>

#include "exoservo/control/loop_config.hpp"
#include "exoservo/core/types.hpp"
#include "exoservo/vision/camera_model.hpp"
#include "exoservo/vision/tag_bundle.hpp"
#include "exoservo/vision/tag_tracker.hpp"

namespace exoservo::session {

/// The session file's `camera:` as the loop's tracker needs it: its lens, the tag bundle on the
/// cuff, the detector's settings, and where the camera is.
struct CameraFiles {
  std::string intrinsics_file;  ///< resolved paths (a recording keeps copies)
  std::string bundle_file;
  std::string detector_file;
  vision::CameraModel intrinsics;
  vision::TagBundle bundle;
  vision::DetectorConfig detector;
  core::Isometry3 T_base_cam = core::Isometry3::Identity();  ///< position_m, look_at_m, image_up_m
};

struct SessionFile {
  std::string path;
  control::LoopConfig loop;
  CameraFiles camera;
};

/// Reads and checks a session file: its top-level keys and its camera's (sim's among them, which
/// sim reads), the loop's sections, the camera's files. ConfigError / InputError name the file.
SessionFile load_session_file(const std::string& path);

}  // namespace exoservo::session
