#include "summary.hpp"

#include <fmt/core.h>

#include <nlohmann/json.hpp>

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

std::string live_summary(const live::LiveRequest& request, const live::LiveOutcome& outcome) {
  const report::RunInfo& info = outcome.info;
  const report::Metrics& metrics = outcome.metrics;
  const robotlink::ClientCounters& c = outcome.link;
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(outcome.metrics_json);
  const auto& live = j["live"];
  std::string s = fmt::format("{} · {} · {} on {} → {}\n", info.exercise, info.controller, info.subject,
                              request.robot_url, request.out_dir);
  s += fmt::format("  {:.2f} s live, ended by {}\n", metrics.duration_s, live["stop_cause"].get<std::string>());
  if (info.cartesian) {
    s += fmt::format("  hand: RMS error {:.2f} mm (max {:.2f} mm) against the encoders, {:.2f} mm as the camera "
                     "measures it\n",
                     metrics.cartesian_rms_m * 1000, metrics.cartesian_max_m * 1000,
                     metrics.cartesian_rms_measured_m * 1000);
    s += fmt::format("  while the path runs ({:.1f} s): RMS {:.2f} mm against the encoders, {:.2f} mm in the base frame\n",
                     metrics.tracking.seconds, metrics.tracking.rms_m * 1000,
                     metrics.base_frame_tracking.rms_m * 1000);
  } else {
    for (int joint : info.moving_joints) {
      s += fmt::format("  joint {} {}: RMS error {:.3f}° (max {:.3f}°) against the encoders\n", joint + 1,
                       info.joint_names[static_cast<std::size_t>(joint)], metrics.rms_error_deg[joint],
                       metrics.max_abs_error_deg[joint]);
    }
  }
  if (live.contains("camera")) {
    const auto& cam = live["camera"];
    s += fmt::format("  camera: {} frames at {:.1f} Hz, {} poses, {} skipped; frame to mailbox p50 {:.1f} ms, p99 {:.1f} ms{}\n",
                     cam["frames"].get<std::uint64_t>(), cam["rate_hz"].get<double>(), cam["detections"].get<std::uint64_t>(),
                     cam["skipped"].get<std::uint64_t>(), cam["delay_ms_p50"].get<double>(), cam["delay_ms_p99"].get<double>(),
                     cam["ended"].get<std::string>().empty() ? "" : "; " + cam["ended"].get<std::string>());
  }
  s += fmt::format("  tick lateness p50 {:.3f} ms, p99 {:.3f} ms, max {:.3f} ms; {} overruns; tick body {:.1f} µs median\n",
                   live["tick_lateness_ms_p50"].get<double>(), live["tick_lateness_ms_p99"].get<double>(),
                   live["tick_lateness_ms_max"].get<double>(), outcome.overruns, metrics.tick_us_p50);
  s += fmt::format("  link: {} states, {} lost, {} late, {} stale ticks, {} corrupt; round trip p50 {:.3f} ms\n", c.states,
                   c.lost, c.late, c.stale_ticks, c.corrupt, j["link"]["round_trip_ms_p50"].get<double>());
  for (const report::SafetyEventRecord& e : info.events) {
    s += fmt::format("  safety: {} at t = {:.3f} s\n", e.kind, e.t);
  }
  return s;
}



std::string replay_summary(const replay::ReplayRequest& request, const replay::ReplayOutcome& outcome) {
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(outcome.metrics_json);
  const nlohmann::ordered_json& replay = j["replay"];
  const double duration = j["duration_s"].get<double>();
  const double wall_s = j["timing"]["wall_s"].get<double>();
  if (replay.value("camera_only", false)) {
    return fmt::format(
        "replay of {} (camera only: the tracker on {} images) → {}\n  {} valid poses (detection rate {:.1f} %), median "
        "reprojection {:.3g} px\n  {:.1f} s of images tracked in {:.2f} s ({:.1f}× real time)\n",
        request.dataset, replay["frames_tracked"].get<std::uint64_t>(), request.out_dir,
        replay["valid"].get<std::uint64_t>(), 100.0 * replay["detection_rate"].get<double>(),
        replay["reprojection_px_median"].get<double>(), duration, wall_s, replay["real_time_factor"].get<double>());
  }
  std::string truth;
  if (replay.contains("against_truth") && !replay["against_truth"]["position_error_rms_m"].is_null() &&
      !replay["against_truth"]["recorded_position_error_rms_m"].is_null()) {
    const nlohmann::ordered_json& t = replay["against_truth"];
    truth = fmt::format("  against the truth: measured position RMS {:.3g} mm (recorded {:.3g} mm), final γ̂ − true d_e "
                        "{:+.2f} mm, d_w {:+.2f} mm\n",
                        t["position_error_rms_m"].get<double>() * 1000.0,
                        t["recorded_position_error_rms_m"].get<double>() * 1000.0,
                        t["gamma_hat_final_error_m"][0].get<double>() * 1000.0,
                        t["gamma_hat_final_error_m"][1].get<double>() * 1000.0);
  }
  return fmt::format(
      "replay of {} ({}) → {}\n  open loop: the recorded motion drove it{}\n  {} measurements ({} frames tracked), "
      "detection rate {:.1f} %, {} compared with the recording: position within {:.3g} mm, rotation within {:.3g}°, "
      "{} with another status\n  γ̂ within {:.3g} mm of the recorded trace; would-be torque against recorded RMS "
      "{:.4g} N·m\n{}  the loop replayed {:.1f} s in {:.2f} s ({:.0f}× real time)\n",
      request.dataset, replay["mode"].get<std::string>(), request.out_dir,
      replay["recording_complete"].get<bool>()
          ? ""
          : "\n  note: the recording did not close cleanly (complete: false): replayed up to its last whole tick",
      replay["measurements"].get<std::uint64_t>(), replay["frames_tracked"].get<std::uint64_t>(),
      100.0 * replay["detection_rate"].get<double>(), replay["measurements_compared"].get<std::uint64_t>(),
      replay["max_position_difference_m"].get<double>() * 1000.0, replay["max_rotation_difference_deg"].get<double>(),
      replay["status_differences"].get<std::uint64_t>(), replay["gamma_hat_max_difference_m"].get<double>() * 1000.0,
      replay["torque_rms_difference_nm"].get<double>(), truth, duration, wall_s,
      replay["real_time_factor"].get<double>());
}

}  // namespace exoservo::apps
