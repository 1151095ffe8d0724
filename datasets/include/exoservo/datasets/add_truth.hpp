// A live run's recording scored against the plant it ran on: `robot-server --truth` logs the true
// state on the server's clock; `run --record` keeps the robot clock's offset from the loop's in
// meta.yaml; add_truth puts the log on the loop's clock and gives the recording a truth/ stream,
// one row per tick, like a simulator's, which `replay` and `dataset export --truth` read.
#pragma once

#include <cstdint>
#include <string>

namespace exoservo::datasets {

struct AddTruthResult {
  std::uint64_t rows = 0;              ///< truth rows written: one per joint row
  /// From meta.yaml: the robot time of the state each tick used, minus the tick's time (the
  /// median over the ticks: the clocks' offset less the state's age at its tick).
  double robot_clock_offset_s = 0.0;
  /// The largest distance between a tick and the truth row taken for it (the log's nearest), s:
  /// half a robot tick on a steady server, more where its cycle was late.
  double largest_time_difference_s = 0.0;
  /// Ticks whose nearest row is more than two server cycles (1 ms) away: a gap in the log (the
  /// server late, or its writer behind: `log_rows_dropped`, from its meta.yaml).
  std::uint64_t far_ticks = 0;
  std::uint64_t log_rows_dropped = 0;
  /// Per tick the largest |q_true − q_encoder| over the joints, deg: its median, 95th percentile
  /// and maximum (the encoders' resolution plus the motion between the state's time and the
  /// tick's, and any encoder fault).
  double joint_difference_median_deg = 0.0;
  double joint_difference_p95_deg = 0.0;
  double joint_difference_max_deg = 0.0;
};

/// Adds `truth_log`'s rows (a `robot-server --truth` dataset) to `recording` (a closed `run
/// --record` dataset without truth/) as truth/data.csv, each tick taking the log's row nearest
/// to it on the robot's clock; meta.yaml counts the new stream. Refuses, naming the reason and
/// writing nothing, a recording of another producer, one that did not close (no clock offset),
/// one that already has truth/, a log that does not cover the recording's span, and a log whose
/// joint positions do not match the recording's encoders (another session's server). The new
/// stream is written under a temporary name and renamed when complete.
AddTruthResult add_truth(const std::string& recording, const std::string& truth_log);

}  // namespace exoservo::datasets
