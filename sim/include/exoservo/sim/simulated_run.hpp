// One simulated session from names or files to the three files a run leaves behind
// (metrics.json, log.csv, report.html). Shared by `sim` and `compare`.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "exoservo/report/metrics.hpp"
#include "exoservo/sim/simulated_world.hpp"

namespace exoservo::sim {

struct SimulationRequest {
  std::string exercise;    ///< name of a shipped exercise or a file
  std::string controller;  ///< name of a shipped controller or a file
  std::string subject;     ///< name of a shipped subject or a file
  std::string robot = "ets-marse";
  std::string config;  ///< session file; empty: the shipped sim/default.yaml
  std::uint64_t seed = 1;
  std::string out_dir;  ///< must not exist or be empty
  std::string camera;   ///< "", or sim/rendered, ideal, off: overrides the session file
  std::string record_dir;  ///< "": no recording; else a dataset of the session (new or empty folder)
  /// "": the loop believes the truth off by the session's uncertainty draw; else a calibration
  /// file (docs/calibration.md): its T_base_cam, and its corrections applied to the nominal model.
  std::string calibration;
  /// "": the tracker uses the session's intrinsics file; else these (a calibrated camera), while
  /// the true camera stays the session's file with its camera_scale.
  std::string intrinsics;
  bool show_progress = true;
  /// The fault matrix: windows of camera blackout added to the session file's, and a link between
  /// the loop and the plant (the driver protocol with its faults).
  std::vector<std::pair<double, double>> extra_blackouts;
  sim::CameraFaults camera_faults;
  sim::PlantLink* link = nullptr;
};

struct SimulationOutcome {
  SimulationRequest request;  ///< what was asked for (names as given)
  report::RunInfo info;
  report::Metrics metrics;
  std::string out_dir;
  /// Time and reference − true error (deg) of each moving joint, every tick, for combined plots.
  std::vector<double> t;
  std::vector<std::vector<double>> moving_error_deg;
  std::vector<double> cartesian_error_mm;  ///< ‖x_ref − x_true‖ every tick
  std::size_t log_rows_dropped = 0;        ///< records the in-memory log had no room for
};

/// Loads everything first (so a bad file fails before any simulation), runs, writes the files.
SimulationOutcome run_simulation(const SimulationRequest& request);

}  // namespace exoservo::sim
