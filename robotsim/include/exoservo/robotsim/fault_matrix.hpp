// `exoservo faults`: every fault case in virtual time, through the same driver protocol (encode,
// decode, the controller's RobotClient, the robot's RobotEndpoint and watchdog) as `run`, with the
// fault injected on the link (robotlink::FaultyChannel), in the robot's sensors, in the camera or
// in the subject. Each case is a `sim` session whose plant sits behind the protocol, described by
// a file of config/faults/ (the fault, the session, its seed); the table says how it ended and
// whether anything unsafe left the controller (docs/safety.md).
#pragma once

#include <string>
#include <vector>

namespace exoservo::robotsim {

struct FaultRow {
  std::string name;
  std::string what;      ///< the fault, in words
  std::string outcome;   ///< tracked, held or stopped (and why); "robot braked" when its watchdog did
  double envelope_violation_deg = 0.0;
  double torque_limit_ratio = 0.0;  ///< max |τ_sent| / limit
  double torque_rate_nm = 0.0;      ///< max |Δτ_sent| per tick
  long nan_commands = 0;
  std::size_t rows_lost = 0;
  double tracking_error = 0.0;      ///< joint cases: worst moving joint's max |error|, deg; Cartesian: RMS mm
  std::string error_unit;
  double watchdog_silent_ms = -1.0;  ///< the robot's watchdog brake: how long it had heard nothing (−1: none)
  bool safe = false;                 ///< no NaN, no torque beyond a limit, no envelope violation
};

struct FaultRequest {
  std::string out_dir;  ///< each case's files in out_dir/<case>/, the table in out_dir/faults.md, .json
  std::string only;     ///< "": every case; else a comma-separated list of case names
  bool show_progress = true;
};

/// Runs the cases; writes the table; returns the rows.
std::vector<FaultRow> run_fault_matrix(const FaultRequest& request);

/// The table as Markdown.
std::string fault_table(const std::vector<FaultRow>& rows);

/// The case names, in the order of their seeds (config/faults/).
std::vector<std::string> fault_case_names();

}  // namespace exoservo::robotsim
