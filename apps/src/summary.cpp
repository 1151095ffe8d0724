#include "summary.hpp"

#include <fmt/core.h>

#include <ctime>
#include <filesystem>

namespace exoservo::apps {

std::string fresh_run_dir(const std::string& parent) {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
  std::string dir = parent + "/" + stamp;
  for (int n = 2; std::filesystem::exists(dir); ++n) {
    dir = parent + "/" + stamp + "-" + std::to_string(n);
  }
  return dir;
}

namespace {

// γ̂ against the plant's true kinematic parameters, and how the filtered prediction error fell.
std::string cartesian_summary(const report::Metrics& m, const report::RunInfo& info) {
  std::string s;
  if (m.gamma_hat_final.size() == 5 && info.gamma_true.size() == 5) {
    s += fmt::format("  {:<24} {:>10} {:>10} {:>10}\n", "kinematic parameter", "true mm", "γ̂ mm", "start mm");
    static const char* const kNames[] = {"upper arm d_e", "forearm d_w", "tool x", "tool y", "tool z"};
    for (std::size_t i = 0; i < 5; ++i) {
      s += fmt::format("  {:<24} {:>10.1f} {:>10.1f} {:>10.1f}\n", kNames[i], info.gamma_true[i] * 1000,
                       m.gamma_hat_final[i] * 1000, i < m.gamma_hat_start.size() ? m.gamma_hat_start[i] * 1000 : 0.0);
    }
  }
  if (info.task == "pose") {
    s += fmt::format("  true orientation error: RMS {:.2f}°, max {:.2f}°\n", m.orientation_rms_deg,
                     m.orientation_max_deg);
  }
  if (m.prediction_error_last_move > 0) {
    s += fmt::format(
        "  filtered prediction error ‖φγ̂ − z‖: first move {:.3g} mm/s, last {:.3g} mm/s ({:.0f}× smaller)\n",
        m.prediction_error_first_move * 1000, m.prediction_error_last_move * 1000,
        m.prediction_error_first_move / m.prediction_error_last_move);
  }
  return s;
}

}  // namespace

std::string summary_table(const sim::SimulationOutcome& o) {
  const report::Metrics& m = o.metrics;
  std::string s = fmt::format("{} · {} · {} (seed {}) → {}\n", o.info.exercise, o.info.controller, o.info.subject,
                              o.info.seed, o.out_dir);
  if (o.info.cartesian) {
    s += cartesian_summary(m, o.info);
  } else {
    s += fmt::format("  {:<24} {:>12} {:>14} {:>12}\n", "joint", "RMS err deg", "max |err| deg", "max |τ| N·m");
    for (int j : o.info.moving_joints) {
      s += fmt::format("  {:<24} {:>12.3f} {:>14.3f} {:>12.2f}\n",
                       fmt::format("{} {}", j + 1, o.info.joint_names[static_cast<std::size_t>(j)]), m.rms_error_deg[j],
                       m.max_abs_error_deg[j], m.torque_max_abs_nm[j]);
    }
  }
  s += fmt::format(
      "  tool error RMS {:.2f} mm (max {:.2f}); RMS ‖τ‖ {:.2f} N·m; above 10 Hz {:.3f} N·m; chattering {:.4f} "
      "N·m/tick (command: {:.3f} N·m, {:.4f} N·m/tick)\n",
      m.cartesian_rms_m * 1000, m.cartesian_max_m * 1000, m.torque_rms_norm_nm, m.torque_high_frequency_rms_nm,
      m.chattering_nm, m.command_high_frequency_rms_nm, m.command_chattering_nm);
  if (o.info.cartesian) {
    s += fmt::format("  while the path runs ({:.1f} s): RMS {:.2f} mm in the camera frame, {:.2f} mm in the base frame\n",
                     m.tracking.seconds, m.tracking.rms_m * 1000, m.base_frame_tracking.rms_m * 1000);
  }
  if (o.info.camera_frames > 0) {
    s += fmt::format("  camera: {} frames, {} poses ({:.0f} %), tool error as measured RMS {:.2f} mm\n",
                     o.info.camera_frames, o.info.camera_detections,
                     100.0 * o.info.camera_detections / o.info.camera_frames, m.cartesian_rms_measured_m * 1000);
  }
  s += fmt::format("  {:.1f} s simulated in {:.2f} s ({:.0f}× real time); tick {:.2f} µs median, {:.2f} µs p99\n",
                   m.duration_s, o.info.wall_seconds, m.real_time_factor, m.tick_us_p50, m.tick_us_p99);
  if (o.info.events.empty()) {
    s += "  safety: no events\n";
  } else {
    for (const report::SafetyEventRecord& e : o.info.events) {
      s += fmt::format("  safety: {} at t = {:.3f} s, joint {}, value {:.4g}, limit {:.4g}{}\n", e.kind, e.t, e.joint,
                       e.value, e.limit, o.info.stopped && e.stops ? " — exercise stopped" : "");
    }
  }
  return s;
}

}  // namespace exoservo::apps
