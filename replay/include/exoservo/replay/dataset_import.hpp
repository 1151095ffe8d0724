// exoservo dataset import: a camera-only dataset (datasets/README.md, producer `import`) from a
// folder of images or a video file plus the camera's intrinsics, so a therapy video recorded by
// another program can be replayed vision-only (`exoservo replay` tracks its images).
#pragma once

#include <string>

namespace exoservo::replay {

struct ImportRequest {
  std::string input;       ///< a folder of images (name order) or a video file
  std::string intrinsics;  ///< the camera's intrinsics file (OpenCV YAML/XML or ROS camera_info)
  std::string out_dir;     ///< the new dataset: new or empty
  std::string timestamps;  ///< CSV, one capture time per frame in ns, first column; "" none
  double fps = 0.0;        ///< frame i at i / fps; 0: --timestamps or the source's own times
  std::string bundle = "hand-cuff";  ///< the tags' bundle, name or file, copied for the replay
  std::string tracker = "default";   ///< detector settings, name or file, copied for the replay
  bool show_progress = true;
};

/// Imports; returns the summary to print. Every input is checked before DIR is created, and a
/// frame that fails midway (a corrupt image, a timestamp missing) removes what was written.
std::string run_import(const ImportRequest& request);

}  // namespace exoservo::replay
