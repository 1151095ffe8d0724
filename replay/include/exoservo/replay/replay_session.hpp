// exoservo replay: a recorded dataset run back through the one session loop in virtual time. The
// recorded encoders drive the tick; the tracker runs again on the recorded images at their capture
// times (with the replayed loop's prior), or, for a dataset without images, the recorded
// measurements are replayed; each measurement reaches the loop at its recorded arrival time. The
// fusion, the filtered regressor and the γ̂ adaptation, the TDE terms and the law all run again,
// and what the law would have commanded is compared with what was recorded. Open loop: the
// recorded motion cannot change.
#pragma once

#include <string>

namespace exoservo::replay {

struct ReplayRequest {
  std::string dataset;
  std::string out_dir;      ///< new or empty
  std::string tracker;      ///< detector settings file; "": the dataset's copy
  std::string intrinsics;   ///< intrinsics file; "": the dataset's copy
  std::string bundle;       ///< bundle name or file; "": the dataset's copy
  std::string controller;   ///< controller name or file; "": the dataset's copy
  std::string calibration;  ///< a file with `T_base_cam: [16]`; "": the dataset's copy
  /// The recorded measurements, not the tracker on the images: the estimators and the law only.
  bool recorded_measurements = false;
  bool show_progress = true;
};

struct ReplayOutcome {
  std::string metrics_json;  ///< metrics.json as written: its `replay` section is what is printed
};

/// Replays, writes metrics.json (with its `replay` section), log.csv and report.html. Every input
/// is read and checked before --out is touched.
ReplayOutcome run_replay(const ReplayRequest& request);

}  // namespace exoservo::replay
