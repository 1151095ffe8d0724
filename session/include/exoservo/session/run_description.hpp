// What a finished session tells its report (report::RunInfo), as sim and run both describe it:
// the names, the robot and the patient's envelope, the task, the supervisor's events and its
// stop, the loop's timing, and for a Cartesian task its moves and the notes of the fusion and the
// path. Each runtime then adds what only it knows (the seed and the truth's parameters, a live
// run's link and lateness).
#pragma once

#include <string>
#include <vector>

#include "exoservo/adaptive/camera_fusion.hpp"
#include "exoservo/control/session_loop.hpp"
#include "exoservo/control/session_tick.hpp"
#include "exoservo/report/metrics.hpp"
#include "exoservo/session/session.hpp"

namespace exoservo::session {

/// `camera_in_loop`: the camera's measurements were fused with the encoders (measured_source).
report::RunInfo describe_run(const LoopSetup& loop, const std::string& subject_name, const control::SessionTick& tick,
                             const control::LoopStats& stats, bool camera_in_loop);

/// A Cartesian path that ran to its end (and was not held for a lost camera).
bool path_finished(const control::SessionTick& tick, const control::LoopStats& stats) noexcept;

/// The report's notes of a Cartesian session: the fusion's changes of state and the path's start
/// in time order, and why the path did not finish if it did not.
std::vector<std::string> session_notes(const std::vector<adaptive::FusionEvent>& fusion_events, double exercise_start,
                                       bool finished, bool camera_lost);

/// log.csv's stride, report.html and metrics.json written into `out_dir` (each complete or not
/// there: report::write_file_atomically).
void write_run_files(const std::string& out_dir, const report::SessionView& view, const report::RunInfo& info,
                     const report::Metrics& metrics, const control::LoopConfig& loop, const std::string& metrics_json);

}  // namespace exoservo::session
