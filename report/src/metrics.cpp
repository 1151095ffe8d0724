#include "exoservo/report/metrics.hpp"

#include <algorithm>
#include <cmath>

#include "exoservo/core/error.hpp"
#include "exoservo/core/statistics.hpp"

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

}  // namespace exoservo::report
