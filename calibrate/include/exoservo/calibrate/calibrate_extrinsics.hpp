// exoservo calibrate extrinsics: a recorded calibration dataset (the plan's dwells) → the
// calibration file (docs/calibration.md).
#pragma once

#include <string>

namespace exoservo::calibrate {

struct ExtrinsicsRequest {
  std::string dataset;
  bool kinematics = false;
  std::string intrinsics;  ///< name or file; "": the dataset's copy
  std::string out;         ///< the calibration file (.yaml); NAME.json beside it
  /// A frame counts when, over the 0.2 s before it, no joint's encoder reading moved by more than
  /// this speed would move it (0.01 rad/s: 2 mrad) plus one count (its smallest step in the recording).
  double still_rad_s = 0.01;
  bool show_progress = true;
};

std::string run_calibrate_extrinsics(const ExtrinsicsRequest& request);

}  // namespace exoservo::calibrate
