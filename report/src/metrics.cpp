#include "exoservo/core/statistics.hpp"
#include "exoservo/report/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "exoservo/core/error.hpp"

namespace exoservo::report {
namespace {

constexpr double kDegreesPerRadian = 180.0 / core::kPi;
constexpr double kHighFrequencyHz = 10.0;  // Metrics::torque_high_frequency_rms_nm

// Chattering and the part above 10 Hz of one torque signal, sample by sample (Metrics says what
// each is). A non-finite sample (a command the law could not compute) is left out.
class TorqueQuality {
 public:
  explicit TorqueQuality(double dt) : low_pass_(std::exp(-2.0 * core::kPi * kHighFrequencyHz * dt)) {}
  void add(const core::Vector7& tau) {
    if (!tau.allFinite()) {
      return;
    }
    if (n_ > 0) {
      change_sq_ += (tau - previous_).squaredNorm();
      low_ = low_pass_ * low_ + (1.0 - low_pass_) * tau;
    } else {
      low_ = tau;  // start the low-pass where the torque is, not at zero
    }
    high_sq_ += (tau - low_).squaredNorm();
    previous_ = tau;
    ++n_;
  }
  double chattering() const { return n_ > 1 ? std::sqrt(change_sq_ / static_cast<double>(n_ - 1)) : 0.0; }
  double high_frequency() const { return n_ > 0 ? std::sqrt(high_sq_ / static_cast<double>(n_)) : 0.0; }

 private:
  double low_pass_;
  core::Vector7 previous_ = core::Vector7::Zero();
  core::Vector7 low_ = core::Vector7::Zero();
  double change_sq_ = 0.0;
  double high_sq_ = 0.0;
  long n_ = 0;
};

class PositionErrorSum {
 public:
  void add(double e) {
    sq_ += e * e;
    max_ = std::max(max_, e);
    ++n_;
  }
  PositionError result(double dt) const {
    return {n_ > 0 ? std::sqrt(sq_ / static_cast<double>(n_)) : 0.0, max_, static_cast<double>(n_) * dt};
  }

 private:
  double sq_ = 0.0;
  double max_ = 0.0;
  long n_ = 0;
};

nlohmann::json seven(const core::Vector7& v) {
  nlohmann::json a = nlohmann::json::array();
  for (int i = 0; i < core::kDof; ++i) {
    a.push_back(v[i]);
  }
  return a;
}

}  // namespace

SessionView::SessionView(const std::vector<control::TickRecord>& records, const std::vector<core::TruthSample>& truth)
    : records_(records), truth_(truth) {
  if (records.size() != truth.size()) {
    throw InputError("report: " + std::to_string(records.size()) + " tick records but " +
                     std::to_string(truth.size()) + " truth samples");
  }
}

void set_robot(RunInfo& info, const kinematics::RobotModel& robot, const control::PatientEnvelope& envelope) {
  info.joint_names.clear();
  info.torque_limits_nm.clear();
  info.workspace_lower_rad.clear();
  info.workspace_upper_rad.clear();
  for (int j = 0; j < core::kDof; ++j) {
    const kinematics::Joint& joint = robot.joints[static_cast<std::size_t>(j)];
    info.joint_names.push_back(joint.name);
    info.torque_limits_nm.push_back(joint.limits.max_torque);
    info.workspace_lower_rad.push_back(std::max(joint.limits.lower, envelope.lower[j]));
    info.workspace_upper_rad.push_back(std::min(joint.limits.upper, envelope.upper[j]));
  }
}

Metrics compute_metrics(const SessionView& log, const RunInfo& info) {
  Metrics m;
  const auto& samples = log;
  m.ticks = static_cast<long>(samples.size());
  if (samples.empty()) {
    return m;
  }
  m.duration_s = samples.back().rec.t - samples.front().rec.t + info.dt;
  core::Vector7 sum_sq = core::Vector7::Zero();
  double cart_sq = 0.0;
  double cart_meas_sq = 0.0;
  double orientation_sq = 0.0;
  double torque_sq = 0.0;
  TorqueQuality sent(info.dt);
  TorqueQuality command(info.dt);
  PositionErrorSum tracking;
  PositionErrorSum before_path;
  PositionErrorSum after_path;
  PositionErrorSum base_frame;
  PositionErrorSum base_frame_tracking;
  core::Vector7 tracking_sum_sq = core::Vector7::Zero();
  long tracking_ticks = 0;
  long counted = 0;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const Row s = samples[k];
    if (info.cartesian && s.rec.phase == control::SessionPhase::kAcquiring) {
      continue;  // waiting for the camera: no reference yet
    }
    ++counted;
    const core::Vector7 e = s.rec.q_ref - s.truth.q;  // DESIGN.md: reference minus actual
    sum_sq += e.cwiseAbs2();
    m.max_abs_error_deg = m.max_abs_error_deg.cwiseMax(e.cwiseAbs() * kDegreesPerRadian);
    m.measured_max_abs_error_deg =
        m.measured_max_abs_error_deg.cwiseMax((s.rec.q_ref - s.rec.q).cwiseAbs() * kDegreesPerRadian);
    const double ex = (s.truth.x_ref - s.truth.x).norm();
    cart_sq += ex * ex;
    m.cartesian_max_m = std::max(m.cartesian_max_m, ex);
    const double ex_base = (s.truth.x_ref_base - s.truth.x_base).norm();
    base_frame.add(ex_base);
    if (s.rec.tracking) {
      tracking.add(ex);
      base_frame_tracking.add(ex_base);
      tracking_sum_sq += e.cwiseAbs2();
      ++tracking_ticks;
    } else if (s.rec.phase == control::SessionPhase::kSettling) {
      before_path.add(ex);
    } else {
      after_path.add(ex);
    }
    cart_meas_sq += (s.truth.x_ref - s.rec.x_measured).squaredNorm();
    orientation_sq += s.truth.orientation_error_rad * s.truth.orientation_error_rad;
    m.orientation_max_deg = std::max(m.orientation_max_deg, s.truth.orientation_error_rad * kDegreesPerRadian);
    torque_sq += s.rec.tau_sent.squaredNorm();
    m.torque_max_abs_nm = m.torque_max_abs_nm.cwiseMax(s.rec.tau_sent.cwiseAbs());
    sent.add(s.rec.tau_sent);
    command.add(s.rec.tau_command);
  }
  m.cartesian_ticks = counted;
  const bool limits = info.torque_limits_nm.size() == 7 && info.workspace_lower_rad.size() == 7 &&
                      info.workspace_upper_rad.size() == 7;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const Row s = samples[k];
    if (s.rec.safety == control::SafetyState::kRunning && s.rec.resistance.allFinite()) {  // what the rule judged
      m.resistance_max_nm = m.resistance_max_nm.cwiseMax(s.rec.resistance.cwiseAbs());
    }
    if (!s.rec.tau_sent.allFinite()) {
      ++m.nan_commands;
      continue;
    }
    if (k > 0 && samples[k - 1].rec.tau_sent.allFinite()) {
      m.torque_rate_max_nm =
          std::max(m.torque_rate_max_nm, (s.rec.tau_sent - samples[k - 1].rec.tau_sent).cwiseAbs().maxCoeff());
    }
    if (!limits) {
      continue;
    }
    for (int j = 0; j < core::kDof; ++j) {
      const auto i = static_cast<std::size_t>(j);
      m.torque_limit_ratio_max = std::max(m.torque_limit_ratio_max, std::abs(s.rec.tau_sent[j]) / info.torque_limits_nm[i]);
      const double outside = std::max({0.0, info.workspace_lower_rad[i] - s.truth.q[j], s.truth.q[j] - info.workspace_upper_rad[i]});
      m.envelope_violation_max_deg = std::max(m.envelope_violation_max_deg, outside * kDegreesPerRadian);
    }
  }
  const double n = static_cast<double>(std::max<long>(counted, 1));
  m.rms_error_deg = (sum_sq / n).cwiseSqrt() * kDegreesPerRadian;
  m.cartesian_rms_m = std::sqrt(cart_sq / n);
  m.tracking = tracking.result(info.dt);
  m.before_path = before_path.result(info.dt);
  m.after_path = after_path.result(info.dt);
  m.base_frame = base_frame.result(info.dt);
  m.base_frame_tracking = base_frame_tracking.result(info.dt);
  m.tracking_rms_error_deg = (tracking_sum_sq / static_cast<double>(std::max<long>(tracking_ticks, 1))).cwiseSqrt() * kDegreesPerRadian;
  m.cartesian_rms_measured_m = std::sqrt(cart_meas_sq / n);
  m.orientation_rms_deg = std::sqrt(orientation_sq / n) * kDegreesPerRadian;
  m.torque_rms_norm_nm = std::sqrt(torque_sq / n);
  m.chattering_nm = sent.chattering();
  m.torque_high_frequency_rms_nm = sent.high_frequency();
  m.command_chattering_nm = command.chattering();
  m.command_high_frequency_rms_nm = command.high_frequency();
  if (info.cartesian) {
    const auto mean_over = [&](double a, double b) {
      double sum = 0.0;
      int count = 0;
      for (const Row s : samples) {
        if (s.rec.t >= a && s.rec.t <= b) {
          sum += s.rec.prediction_error;
          ++count;
        }
      }
      return count > 0 ? sum / count : 0.0;
    };
    if (!info.moves.empty()) {
      m.prediction_error_first_move = mean_over(info.moves.front().first, info.moves.front().second);
      m.prediction_error_last_move = mean_over(info.moves.back().first, info.moves.back().second);
    }
    const auto first_measured =
        std::find_if(samples.begin(), samples.end(), [](const Row s) { return s.rec.phase != control::SessionPhase::kAcquiring; });
    const Row start = first_measured != samples.end() ? *first_measured : samples.front();
    m.swivel_start_deg = start.truth.swivel_rad * kDegreesPerRadian;
    m.swivel_end_deg = samples.back().truth.swivel_rad * kDegreesPerRadian;
    m.swivel_min_deg = m.swivel_max_deg = m.swivel_start_deg;
    for (auto s = first_measured; s != samples.end(); ++s) {
      m.swivel_min_deg = std::min(m.swivel_min_deg, (*s).truth.swivel_rad * kDegreesPerRadian);
      m.swivel_max_deg = std::max(m.swivel_max_deg, (*s).truth.swivel_rad * kDegreesPerRadian);
    }
    for (int i = 0; i < 5; ++i) {
      m.gamma_hat_start.push_back(start.rec.gamma_hat[i]);
      m.gamma_hat_final.push_back(samples.back().rec.gamma_hat[i]);
    }
  }
  m.tick_us_p50 = core::percentile(info.tick_us, 50);
  m.tick_us_p99 = core::percentile(info.tick_us, 99);
  m.tick_us_max = info.tick_us.empty() ? 0.0 : *std::max_element(info.tick_us.begin(), info.tick_us.end());
  m.real_time_factor = info.wall_seconds > 0.0 ? m.duration_s / info.wall_seconds : 0.0;
  for (int j : info.moving_joints) {
    if (m.max_abs_error_deg[j] >= m.worst_moving_max_abs_error_deg) {
      m.worst_moving_max_abs_error_deg = m.max_abs_error_deg[j];
      m.worst_moving_joint = j;
    }
    if (m.measured_max_abs_error_deg[j] >= m.worst_moving_measured_max_abs_error_deg) {
      m.worst_moving_measured_max_abs_error_deg = m.measured_max_abs_error_deg[j];
      m.worst_moving_measured_joint = j;
    }
  }
  return m;
}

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

std::string log_csv(const SessionView& log, int stride) {
  std::string out = "t_s";
  const auto add_columns = [&out](const char* prefix, const char* unit) {
    for (int j = 1; j <= core::kDof; ++j) {
      out += std::string(",") + prefix + std::to_string(j) + "_" + unit;
    }
  };
  add_columns("q_ref", "rad");
  add_columns("q", "rad");
  add_columns("q_true", "rad");
  add_columns("dq_ref", "rad_s");
  add_columns("dq", "rad_s");
  add_columns("dq_true", "rad_s");
  add_columns("tau_cmd", "nm");
  add_columns("tau_sent", "nm");
  add_columns("tau_joint", "nm");
  out += ",x_ref_m,y_ref_m,z_ref_m,x_true_m,y_true_m,z_true_m,x_meas_m,y_meas_m,z_meas_m,safety";
  out += ",phase,fusion,gamma_d_e_m,gamma_d_w_m,gamma_tool_x_m,gamma_tool_y_m,gamma_tool_z_m";
  add_columns("H_hat", "rad_s2");
  add_columns("eps_hat", "rad_s2");
  out += ",prediction_error_m_s,orientation_error_deg,swivel_deg";
  add_columns("resistance", "nm");
  out += ",task_rate\n";
  char buf[32];
  const auto put = [&](double v) {
    std::snprintf(buf, sizeof buf, ",%.9g", v);
    out += buf;
  };
  const auto& samples = log;
  for (std::size_t k = 0; k < samples.size(); k += static_cast<std::size_t>(std::max(1, stride))) {
    const Row s = samples[k];
    std::snprintf(buf, sizeof buf, "%.6f", s.rec.t);
    out += buf;
    for (const core::Vector7* v :
         {&s.rec.q_ref, &s.rec.q, &s.truth.q, &s.rec.dq_ref, &s.rec.dq, &s.truth.dq, &s.rec.tau_command, &s.rec.tau_sent, &s.truth.tau_joint}) {
      for (int j = 0; j < core::kDof; ++j) {
        put((*v)[j]);
      }
    }
    for (const core::Vector3* v : {&s.truth.x_ref, &s.truth.x, &s.rec.x_measured}) {
      for (int j = 0; j < 3; ++j) {
        put((*v)[j]);
      }
    }
    // The enums as their numbers (report/README.md lists them).
    out += "," + std::to_string(static_cast<int>(s.rec.safety)) + "," + std::to_string(static_cast<int>(s.rec.phase)) +
           "," + std::to_string(static_cast<int>(s.rec.fusion));
    for (int i = 0; i < 5; ++i) {
      put(s.rec.gamma_hat[i]);
    }
    for (const core::Vector7* v : {&s.rec.H_hat, &s.rec.eps_hat}) {
      for (int j = 0; j < core::kDof; ++j) {
        put((*v)[j]);
      }
    }
    put(s.rec.prediction_error);
    put(s.truth.orientation_error_rad * kDegreesPerRadian);
    put(s.truth.swivel_rad * kDegreesPerRadian);
    for (int j = 0; j < core::kDof; ++j) {
      put(s.rec.resistance[j]);
    }
    put(s.rec.task_rate);
    out += "\n";
  }
  return out;
}

}  // namespace exoservo::report
