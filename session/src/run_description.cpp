#include "exoservo/session/run_description.hpp"

#include <fmt/core.h>

#include <algorithm>

#include "exoservo/report/html_report.hpp"
#include "exoservo/report/output_files.hpp"

namespace exoservo::session {

bool path_finished(const control::SessionTick& tick, const control::LoopStats& stats) noexcept {
  return tick.task().is_cartesian() && tick.phases().phase() == control::SessionPhase::kExercising &&
         tick.finished(stats.end_time);
}

report::RunInfo describe_run(const LoopSetup& loop, const std::string& subject_name, const control::SessionTick& tick,
                             const control::LoopStats& stats, bool camera_in_loop) {
  report::RunInfo info;
  info.controller = tick.controller().name();
  info.exercise = loop.task.name();
  info.subject = subject_name;
  info.dt = loop.tick.dt;
  report::set_robot(info, loop.robot, loop.envelope);
  const control::SafetySupervisor& supervisor = tick.supervisor();
  info.stopped = supervisor.stopped();
  for (std::size_t i = 0; i < supervisor.event_count(); ++i) {
    const control::SafetyEvent& e = supervisor.event(i);
    info.events.push_back(
        {e.t, control::to_string(e.kind), e.joint + 1, e.value, e.limit, control::stops_session(e.kind)});
  }
  info.tick_us = stats.tick_us;
  info.wall_seconds = stats.wall_seconds;
  info.measured_source = camera_in_loop ? "camera (fused with the encoders)" : "encoders";
  if (!loop.task.is_cartesian()) {
    info.moving_joints = loop.task.moving_joints();
    return info;
  }
  info.cartesian = true;
  info.task = loop.task.cartesian_task() == control::CartesianTask::kPosition ? "position" : "pose";
  const control::PhaseMachine& phases = tick.phases();
  if (phases.exercise_start() >= 0.0) {
    for (const auto& [a, b] : loop.task.moves()) {
      info.moves.emplace_back(phases.exercise_start() + a, phases.exercise_start() + b);
    }
  }
  std::vector<adaptive::FusionEvent> fusion_events;
  for (std::size_t i = 0; i < tick.fusion().event_count(); ++i) {
    fusion_events.push_back(tick.fusion().event(i));
  }
  info.notes = session_notes(fusion_events, phases.exercise_start(), path_finished(tick, stats),
                             phases.phase() == control::SessionPhase::kHolding);
  return info;
}

std::vector<std::string> session_notes(const std::vector<adaptive::FusionEvent>& fusion_events, double exercise_start,
                                       bool finished, bool camera_lost) {
  std::vector<std::pair<double, std::string>> notes;
  for (const adaptive::FusionEvent& e : fusion_events) {
    notes.emplace_back(
        e.t, fmt::format("t = {:.3f} s: {} → {}", e.t, adaptive::to_string(e.from), adaptive::to_string(e.to)));
  }
  if (exercise_start >= 0.0) {
    notes.emplace_back(exercise_start, fmt::format("t = {:.3f} s: the path starts", exercise_start));
  }
  std::stable_sort(notes.begin(), notes.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::string> out;
  for (auto& [t, text] : notes) {
    out.push_back(std::move(text));
  }
  if (!finished) {
    out.push_back(camera_lost ? "the camera was lost: the posture was held" : "the path did not finish");
  }
  return out;
}

void write_run_files(const std::string& out_dir, const report::SessionView& view, const report::RunInfo& info,
                     const report::Metrics& metrics, const control::LoopConfig& loop, const std::string& metrics_json) {
  report::write_file_atomically(out_dir + "/log.csv", report::log_csv(view, static_cast<int>(control::log_stride(loop))));
  report::write_file_atomically(out_dir + "/report.html", report::html_report(view, info, metrics));
  report::write_file_atomically(out_dir + "/metrics.json", metrics_json);
}

}  // namespace exoservo::session
