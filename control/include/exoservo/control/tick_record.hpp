// What the loop knows of one tick, as it goes to the log and the recorder: the measured state,
// the reference, the commands, the phases and the estimators. Nothing here comes from a
// simulator's truth (core::TruthSample holds that, beside it). Positions are in the task's frame:
// the camera frame for a Cartesian task, the base frame for a joint one.
#pragma once

#include <cstddef>
#include <vector>

#include "exoservo/adaptive/camera_fusion.hpp"
#include "exoservo/control/session_states.hpp"
#include "exoservo/core/pose_measurement.hpp"
#include "exoservo/kinematics/regressor.hpp"

namespace exoservo::control {

using core::Isometry3;
using core::Matrix3;
using core::Vector3;
using core::Vector7;
using kinematics::Vector5;

struct TickRecord {
  double t = 0.0;  ///< loop time, s
  SessionPhase phase = SessionPhase::kAcquiring;
  SafetyState safety = SafetyState::kRunning;
  adaptive::FusionState fusion = adaptive::FusionState::kWaiting;
  Vector7 q_ref = Vector7::Zero();        ///< joint reference (the held posture outside it), rad
  Vector7 dq_ref = Vector7::Zero();       ///< rad/s
  Vector7 q = Vector7::Zero();            ///< measured (encoders), rad
  Vector7 dq = Vector7::Zero();           ///< measured (the observer's, or the drive's filtered difference), rad/s
  /// A new state arrived for this tick; false: the driver repeated the last one (a live link's
  /// stale tick), which the observer and the supervisor's drive and resistance checks skip.
  bool fresh = true;
  Vector7 tau_command = Vector7::Zero();  ///< the law's (or the hold's) output, N·m
  Vector7 tau_sent = Vector7::Zero();     ///< after the safety supervisor, N·m
  /// x_d, the hand's reference (Cartesian tasks), m; NaN for joint tasks, whose reference is in
  /// joint space (the simulator's truth gives where it puts the real tool).
  Vector3 x_ref = Vector3::Zero();
  Vector3 x_measured = Vector3::Zero();   ///< where the loop believes it is (fused camera and encoders), m
  Matrix3 R_ref = Matrix3::Identity();    ///< the hand orientation the task holds (camera frame)
  Vector5 gamma_hat = Vector5::Zero();    ///< γ̂ of this tick's model
  Vector7 H_hat = Vector7::Zero();        ///< TDE estimate Ĥ (24), rad/s²
  Vector7 eps_hat = Vector7::Zero();      ///< recursive estimate ε̂ (25), rad/s²
  double prediction_error = 0.0;          ///< ‖φ γ̂ − z‖ (22), m/s
  Vector7 resistance = Vector7::Zero();   ///< ρ, the joint torque the nominal model leaves unexplained, N·m
  double task_rate = 1.0;                 ///< the reference's speed: 1 running, 0 paused for resistance
  bool paused = false;                    ///< the supervisor pauses the exercise for resistance
  /// The reference runs: a joint task's trajectory, a Cartesian path from its start to its end on
  /// the task's clock; not the settle before the path, the dwell after it, a hold, or a pause for
  /// resistance once the reference has stopped (task_rate 0). The report's
  /// tracking-phase error is taken over these ticks.
  bool tracking = false;
};

/// Where the loop's records go: memory (SessionLog), a dataset writer. Called in the tick:
/// real-time safe, never blocks, never throws.
class Recorder {
 public:
  virtual ~Recorder() = default;
  /// Each tick's record, after the tick.
  virtual void record(const TickRecord& record) noexcept = 0;
  /// Each camera measurement as the tick took it from the mailbox (t_arrival: the tick's time).
  virtual void measurement(double /*t_arrival*/, const core::PoseMeasurement& /*m*/) noexcept {}
};

/// Records kept in memory, the room reserved before the loop starts so the tick never allocates.
class SessionLog final : public Recorder {
 public:
  void reserve(std::size_t ticks) { records_.reserve(ticks); }
  /// Appends if there is reserved room; counts the record as dropped otherwise.
  void record(const TickRecord& r) noexcept override {
    if (records_.size() == records_.capacity()) {
      ++dropped_;
      return;
    }
    records_.push_back(r);
  }
  const std::vector<TickRecord>& records() const noexcept { return records_; }
  std::size_t size() const noexcept { return records_.size(); }
  std::size_t dropped() const noexcept { return dropped_; }

 private:
  std::vector<TickRecord> records_;
  std::size_t dropped_ = 0;
};

/// The in-memory log and a second recorder (a dataset's), fed the same records; the measurements
/// go to the second only (the log keeps none).
class TeeRecorder final : public Recorder {
 public:
  TeeRecorder(SessionLog& log, Recorder* extra) : log_(log), extra_(extra) {}
  void record(const TickRecord& r) noexcept override {
    log_.record(r);
    if (extra_ != nullptr) {
      extra_->record(r);
    }
  }
  void measurement(double t, const core::PoseMeasurement& m) noexcept override {
    if (extra_ != nullptr) {
      extra_->measurement(t, m);
    }
  }

 private:
  SessionLog& log_;
  Recorder* extra_;
};

}  // namespace exoservo::control
