// metrics.json (schema exoservo.metrics/1; report/README.md lists its keys).
#include <nlohmann/json.hpp>

#include "exoservo/core/statistics.hpp"
#include "exoservo/report/metrics.hpp"

namespace exoservo::report {
namespace {

nlohmann::json seven(const core::Vector7& v) {
  nlohmann::json a = nlohmann::json::array();
  for (int i = 0; i < core::kDof; ++i) {
    a.push_back(v[i]);
  }
  return a;
}

}  // namespace

std::string metrics_json(const Metrics& m, const RunInfo& info) {
  nlohmann::ordered_json j;
  j["schema"] = "exoservo.metrics/1";
  j["controller"] = info.controller;
  j["exercise"] = info.exercise;
  j["subject"] = info.subject;
  j["seed"] = info.seed;
  j["duration_s"] = m.duration_s;
  j["ticks"] = m.ticks;
  j["dt_s"] = info.dt;
  j["scored_against"] = info.scored_against;
  nlohmann::ordered_json moving = nlohmann::ordered_json::array();
  for (int joint : info.moving_joints) {
    moving.push_back(joint + 1);
  }
  // A Cartesian task has no joint reference (q_ref is the posture held outside the law's phases):
  // its joints have no error to report.
  if (!info.cartesian) {
    j["joint"] = {{"rms_error_deg", seven(m.rms_error_deg)},
                  {"tracking_rms_error_deg", seven(m.tracking_rms_error_deg)},
                  {"max_abs_error_deg", seven(m.max_abs_error_deg)},
                  {"moving", moving},
                  {"worst_moving_max_abs_error_deg", m.worst_moving_max_abs_error_deg},
                  {"worst_moving_joint", m.worst_moving_joint + 1},
                  {"measured_max_abs_error_deg", seven(m.measured_max_abs_error_deg)},
                  {"worst_moving_measured_max_abs_error_deg", m.worst_moving_measured_max_abs_error_deg},
                  {"worst_moving_measured_joint", m.worst_moving_measured_joint + 1}};
  }
  const auto position_error = [](const PositionError& e) {
    return nlohmann::ordered_json{{"rms_error_m", e.rms_m}, {"max_error_m", e.max_m}, {"seconds", e.seconds}};
  };
  j["cartesian"] = {{"rms_error_m", m.cartesian_rms_m},
                    {"max_error_m", m.cartesian_max_m},
                    {"rms_error_measured_m", m.cartesian_rms_measured_m},
                    {"measured_by", info.measured_source},
                    {"tracking", position_error(m.tracking)},
                    {"before_path", position_error(m.before_path)},
                    {"after_path", position_error(m.after_path)}};
  if (info.cartesian) {
    j["cartesian"]["base_frame"] = {{"all", position_error(m.base_frame)},
                                    {"tracking", position_error(m.base_frame_tracking)}};
  }
  if (info.task == "pose") {
    j["cartesian"]["rms_orientation_error_deg"] = m.orientation_rms_deg;
    j["cartesian"]["max_orientation_error_deg"] = m.orientation_max_deg;
  }
  if (info.cartesian) {
    j["cartesian"]["elbow_swivel_deg"] = {
        {"start", m.swivel_start_deg}, {"end", m.swivel_end_deg}, {"min", m.swivel_min_deg}, {"max", m.swivel_max_deg}};
  }
  j["torque"] = {
      {"rms_norm_nm", m.torque_rms_norm_nm},
      {"max_abs_nm", seven(m.torque_max_abs_nm)},
      {"chattering", m.chattering_nm},
      {"chattering_definition", "RMS over ticks of the norm of the change of the sent torque, N·m per tick"},
      {"high_frequency_rms_nm", m.torque_high_frequency_rms_nm},
      {"high_frequency_definition", "RMS of the norm of the sent torque minus its first-order 10 Hz low-pass, N·m"},
      {"command_chattering", m.command_chattering_nm},
      {"command_high_frequency_rms_nm", m.command_high_frequency_rms_nm},
      {"command_definition", "the same two of the controller's command, before the supervisor's limits"}};
  nlohmann::ordered_json statuses = nlohmann::ordered_json::object();
  for (const auto& [status, count] : info.camera_statuses) {
    statuses[status] = count;
  }
  j["vision"] = {{"frames", info.camera_frames},
                 {"detections", info.camera_detections},
                 {"latency_ms_p50", core::percentile(info.camera_latency_ms, 50)},
                 {"mailbox_dropped", info.mailbox_dropped},
                 {"by_status", statuses}};
  j["timing"] = {{"tick_us_p50", m.tick_us_p50},
                 {"tick_us_p99", m.tick_us_p99},
                 {"tick_us_max", m.tick_us_max},
                 {"real_time_factor", m.real_time_factor},
                 {"wall_s", info.wall_seconds}};
  nlohmann::ordered_json events = nlohmann::ordered_json::array();
  for (const SafetyEventRecord& e : info.events) {
    events.push_back({{"t_s", e.t},
                      {"kind", e.kind},
                      {"joint", e.joint},
                      {"value", e.value},
                      {"limit", e.limit},
                      {"stops", e.stops}});
  }
  j["safety"] = {{"stopped", info.stopped},
                 {"events", events},
                 {"nan_commands", m.nan_commands},
                 {"torque_limit_ratio_max", m.torque_limit_ratio_max},
                 {"torque_rate_max_nm_per_tick", m.torque_rate_max_nm},
                 {"envelope_violation_max_deg", m.envelope_violation_max_deg},
                 {"resistance_max_nm", std::vector<double>(m.resistance_max_nm.data(), m.resistance_max_nm.data() + core::kDof)}};
  if (!info.recording_dir.empty()) {
    nlohmann::ordered_json recording = {{"dataset", info.recording_dir}};
    for (const auto& [key, value] : info.recording) {
      recording[key] = value;
    }
    j["recording"] = recording;
  }
  if (info.cartesian) {
    nlohmann::ordered_json notes = nlohmann::ordered_json::array();
    for (const std::string& n : info.notes) {
      notes.push_back(n);
    }
    j["adaptive"] = {
        {"task", info.task},
        {"parameters", {"d_e_m", "d_w_m", "tool_x_m", "tool_y_m", "tool_z_m"}},
        {"gamma_hat_start", m.gamma_hat_start},
        {"gamma_hat_final", m.gamma_hat_final},
        {"gamma_true", info.gamma_true},
        {"camera_scale_error", info.camera_scale},
        {"prediction_error_first_move_m_s", m.prediction_error_first_move},
        {"prediction_error_last_move_m_s", m.prediction_error_last_move},
        {"prediction_error_ratio",
         m.prediction_error_last_move > 0 ? m.prediction_error_first_move / m.prediction_error_last_move : 0.0},
        {"ticks_measured", m.cartesian_ticks},
        {"events", notes}};
  }
  return j.dump(2) + "\n";
}

}  // namespace exoservo::report
