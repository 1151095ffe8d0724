// exoservo calibrate extrinsics: a recorded calibration dataset (the plan's dwells) → the
// calibration file (docs/calibration.md).
#pragma once

#include <string>

namespace exoservo::apps {

struct ExtrinsicsRequest {
  std::string dataset;
  bool kinematics = false;
  std::string intrinsics;  ///< name or file; "": the dataset's copy
  std::string out;         ///< the calibration file (.yaml); NAME.json beside it
  double still_rad_s = 0.01;  ///< a frame counts when every joint is slower than this
  bool show_progress = true;
};

std::string run_calibrate_extrinsics(const ExtrinsicsRequest& request);

}  // namespace exoservo::apps
