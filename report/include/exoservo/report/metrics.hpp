// The figures a run is judged by (DESIGN.md, "What a run leaves behind"). RMS values follow
// Brahmi et al. §4.3: sqrt(1/N Σ ‖e_k‖²) over every tick.
#pragma once

#include <string>
#include <vector>

#include <cstddef>
#include <iterator>

#include "exoservo/control/patient_envelope.hpp"
#include "exoservo/control/tick_record.hpp"
#include "exoservo/core/truth_sample.hpp"
#include "exoservo/kinematics/robot_model.hpp"

namespace exoservo::report {

/// One tick as the report sees it: what the loop knew, and the simulator's truth beside it.
struct Row {
  const control::TickRecord& rec;
  const core::TruthSample& truth;
};

/// A session's records with their truth, tick by tick. Throws InputError unless both have the
/// same length.
class SessionView {
 public:
  SessionView(const std::vector<control::TickRecord>& records, const std::vector<core::TruthSample>& truth);
  std::size_t size() const noexcept { return records_.size(); }
  bool empty() const noexcept { return records_.empty(); }
  Row operator[](std::size_t k) const noexcept { return {records_[k], truth_[k]}; }
  Row front() const noexcept { return (*this)[0]; }
  Row back() const noexcept { return (*this)[size() - 1]; }

  class Iterator {
   public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = Row;
    using difference_type = std::ptrdiff_t;
    using pointer = void;
    using reference = Row;
    Iterator(const SessionView* view, std::size_t k) noexcept : view_(view), k_(k) {}
    Row operator*() const noexcept { return (*view_)[k_]; }
    Iterator& operator++() noexcept {
      ++k_;
      return *this;
    }
    bool operator==(const Iterator& o) const noexcept { return k_ == o.k_; }
    bool operator!=(const Iterator& o) const noexcept { return k_ != o.k_; }
    std::size_t index() const noexcept { return k_; }

   private:
    const SessionView* view_;
    std::size_t k_;
  };
  Iterator begin() const noexcept { return {this, 0}; }
  Iterator end() const noexcept { return {this, size()}; }

 private:
  const std::vector<control::TickRecord>& records_;
  const std::vector<core::TruthSample>& truth_;
};

struct SafetyEventRecord {
  double t = 0.0;
  std::string kind;
  int joint = -1;  ///< 1..7, 0 when not joint-specific
  double value = 0.0;
  double limit = 0.0;
  bool stops = true;  ///< false for the events a session goes on after (a pause for resistance, its resume)
};

struct RunInfo {
  std::string controller;
  std::string exercise;
  std::string subject;
  std::uint64_t seed = 0;
  double dt = 0.0;
  std::vector<std::string> joint_names;  ///< 7
  /// The robot's limits, for the safety figures (empty: not scored).
  std::vector<double> torque_limits_nm;     ///< 7, N·m
  std::vector<double> workspace_lower_rad;  ///< 7
  std::vector<double> workspace_upper_rad;  ///< 7
  std::vector<int> moving_joints;        ///< 0-based
  bool stopped = false;
  std::vector<SafetyEventRecord> events;
  std::vector<double> tick_us;  ///< wall time per tick (not part of the log)
  double wall_seconds = 0.0;
  std::string measured_source = "encoders";  ///< what x_measured came from
  /// What the errors are taken against: a simulator's truth, or (a live run) the encoders.
  std::string scored_against = "the simulator's truth";
  bool live = false;  ///< a live run on the wall clock (`run`), not a simulation
  int camera_frames = 0;
  int camera_detections = 0;
  std::vector<double> camera_latency_ms;
  std::vector<std::pair<std::string, int>> camera_statuses;  ///< measurements by status
  std::uint64_t mailbox_dropped = 0;  ///< measurements lost to a full mailbox (never waited for)
  std::string recording_dir;           ///< the dataset the session was recorded into ("" if none)
  std::vector<std::pair<std::string, double>> recording;  ///< its counts and size
  // Cartesian sessions: positions in the log are camera-frame; metrics use the ticks from the
  // settling phase on (before it the loop waits for the camera and the reference is undefined).
  bool cartesian = false;
  std::string task;                              ///< "position" or "pose"
  std::vector<std::pair<double, double>> moves;  ///< the path's moves, loop time, s
  std::vector<double> gamma_true;                ///< the plant's d_e, d_w, tool offset
  double camera_scale = 0.0;                     ///< the true focal length over the file's, − 1
  std::vector<std::string> notes;                ///< fusion and phase events, as text
};

/// A position error over a set of ticks: its RMS and largest value, and how long the set lasts.
struct PositionError {
  double rms_m = 0.0;
  double max_m = 0.0;
  double seconds = 0.0;
};

struct Metrics {
  double duration_s = 0.0;
  long ticks = 0;
  core::Vector7 rms_error_deg = core::Vector7::Zero();  ///< reference − true, per joint
  core::Vector7 max_abs_error_deg = core::Vector7::Zero();
  /// Reference − measured (the encoders): the error the controller sees and the papers report (a
  /// real robot has no other); it misses the encoders' zero offsets, which the true error holds.
  core::Vector7 measured_max_abs_error_deg = core::Vector7::Zero();
  double cartesian_rms_m = 0.0;
  double cartesian_max_m = 0.0;
  double cartesian_rms_measured_m = 0.0;
  /// The tool error split by what the reference does: while it runs (TickRecord::tracking: the
  /// figure a tracking controller is judged by), before it (a Cartesian task settling at x0) and
  /// after it (the dwell at its end, a hold). cartesian_rms_m is taken over all three.
  PositionError tracking;
  PositionError before_path;
  PositionError after_path;
  /// Cartesian tasks: the same error in the base (patient's) frame, where the path is prescribed
  /// (TruthSample::x_ref_base), over all three and while the reference runs.
  PositionError base_frame;
  PositionError base_frame_tracking;
  /// Joint tasks: the joints' RMS error while the trajectory runs, deg (rms_error_deg adds the
  /// settle after it).
  core::Vector7 tracking_rms_error_deg = core::Vector7::Zero();
  /// Pose tasks: RMS and largest angle between the true and the held hand orientation, deg.
  double orientation_rms_deg = 0.0;
  double orientation_max_deg = 0.0;
  double torque_rms_norm_nm = 0.0;  ///< RMS of ‖τ_sent‖
  core::Vector7 torque_max_abs_nm = core::Vector7::Zero();
  /// RMS over ticks of ‖τ_k − τ_{k−1}‖ (N·m per tick): high-frequency torque activity.
  double chattering_nm = 0.0;
  /// RMS of ‖τ − τ_low‖, τ_low the sent torque through a first-order 10 Hz low-pass: the part a
  /// person feels as vibration rather than as motion (voluntary arm motion and the therapy paths
  /// stay below a few hertz), N·m.
  double torque_high_frequency_rms_nm = 0.0;
  /// The same two of the controller's command, before the supervisor's rate and torque limits:
  /// the sent torque's figures alone would read the limiter, not the law.
  double command_chattering_nm = 0.0;
  double command_high_frequency_rms_nm = 0.0;
  // Safety figures over every tick (the fault matrix's columns): what was sent and where the arm
  // really went.
  long nan_commands = 0;                    ///< ticks whose sent torque held NaN or inf
  double torque_limit_ratio_max = 0.0;      ///< max over ticks and joints of |τ_sent| / limit
  double torque_rate_max_nm = 0.0;          ///< max over ticks and joints of |Δτ_sent|, N·m per tick
  double envelope_violation_max_deg = 0.0;  ///< how far the true joints went outside the workspace ∩ envelope
  /// max over ticks of |ρ|, the resistance estimate the supervisor pauses on, per joint, N·m
  core::Vector7 resistance_max_nm = core::Vector7::Zero();
  double tick_us_p50 = 0.0;
  double tick_us_p99 = 0.0;
  double tick_us_max = 0.0;
  double real_time_factor = 0.0;  ///< simulated seconds per wall second
  /// The largest max_abs_error_deg over the exercise's moving joints, and which joint (0-based).
  double worst_moving_max_abs_error_deg = 0.0;
  int worst_moving_joint = -1;
  /// The same over measured_max_abs_error_deg (its joint may differ).
  double worst_moving_measured_max_abs_error_deg = 0.0;
  int worst_moving_measured_joint = -1;
  // Cartesian sessions.
  std::vector<double> gamma_hat_start;  ///< γ̂ when the loop first measured (the nominal model)
  std::vector<double> gamma_hat_final;
  double prediction_error_first_move = 0.0;  ///< mean ‖φ γ̂ − z‖ over the first move, m/s
  double prediction_error_last_move = 0.0;   ///< ... over the last move
  long cartesian_ticks = 0;                  ///< ticks the Cartesian figures are computed over
  /// The true elbow swivel angle (the arm's redundancy) at the first measurement, at the end, and
  /// its range in between, deg: what the null-space posture pull keeps human-like.
  double swivel_start_deg = 0.0;
  double swivel_end_deg = 0.0;
  double swivel_min_deg = 0.0;
  double swivel_max_deg = 0.0;
};

Metrics compute_metrics(const SessionView& log, const RunInfo& info);

/// Fills info's joint names and the limits the safety figures are scored against: the robot's
/// workspace, narrowed to the patient's envelope where it is set.
void set_robot(RunInfo& info, const kinematics::RobotModel& robot, const control::PatientEnvelope& envelope = {});

/// metrics.json text (schema exoservo.metrics/1).
std::string metrics_json(const Metrics& metrics, const RunInfo& info);

/// log.csv text: one row every `stride` ticks; the columns are documented in report/README.md.
std::string log_csv(const SessionView& log, int stride);

}  // namespace exoservo::report
