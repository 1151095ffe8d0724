#include "exoservo/control/session_tick.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "exoservo/core/error.hpp"
#include "exoservo/kinematics/dynamics.hpp"

namespace exoservo::control {

std::int64_t session_max_ticks(const TherapyTask& task, const SessionTickConfig& config,
                               const SupervisorLimits& limits) noexcept {
  return task.max_ticks(config.settle_after, config.settle_time, config.dt) +
         static_cast<std::int64_t>(std::ceil(limits.resistance.pause_budget / config.dt));
}

SessionTick::SessionTick(TherapyTask task, std::unique_ptr<Controller> controller, SafetySupervisor supervisor,
                         adaptive::CameraFusion fusion, adaptive::EstimatedKinematics model, SessionTickConfig config)
    : task_(std::move(task)),
      controller_(std::move(controller)),
      supervisor_(std::move(supervisor)),
      fusion_(fusion),
      model_(std::move(model)),
      config_(config),
      observer_(config.observer.bandwidth_hz > 0.0
                    ? std::optional<adaptive::JointObserver>(std::in_place, config.dt, config.observer)
                    : std::nullopt),
      phases_(task_.space(), config.settle_time, task_.duration()),
      q_hold_(task_.rest()),
      joint_end_(static_cast<double>(task_.max_ticks(config.settle_after, config.settle_time, config.dt) - 1) *
                 config.dt) {
  if (!controller_) {
    throw InputError("session tick: no controller");
  }
  if (controller_->space() != task_.space()) {
    throw InputError("session tick: controller '" + controller_->name() + "' is a " +
                     (task_.is_cartesian() ? "joint-space" : "Cartesian") + " law and exercise '" + task_.name() +
                     "' a " + (task_.is_cartesian() ? "Cartesian" : "joint-space") + " task");
  }
}

void SessionTick::take_measurements(double t, core::MeasurementMailbox& mailbox, Recorder& recorder) noexcept {
  core::PoseMeasurement m;
  while (mailbox.take(m)) {
    recorder.measurement(t, m);
    fusion_.measure(t, m, model_);  // arrival time = this tick; rejected ones are counted there
  }
}

void SessionTick::operator()(double t, core::RobotDriver& driver, core::MeasurementMailbox& mailbox, Recorder& recorder,
                             TickRecord& record) noexcept {
  core::RobotState state = driver.read();
  state.t = t;
  estimate_joint_motion(t, state);
  if (!driver.link_ok() && supervisor_.state() == SafetyState::kRunning) {
    supervisor_.request_stop(t, SafetyEventKind::kCommunication);  // the communication watchdog
  }
  take_measurements(t, mailbox, recorder);
  advance_task_clock(t);
  fusion_.record(t, state.q, state.dq);
  model_.evaluate(state.q);  // the tick's one forward kinematics pass
  const Isometry3 T_hat = fusion_.estimate(t, model_);

  const PhaseMachine::Change change = phases_.advance(t, fusion_.state());
  if (change == PhaseMachine::Change::kLawTakesOver) {
    x0_ = T_hat.translation();
    R0_ = T_hat.linear();
  }
  if (change == PhaseMachine::Change::kPathStarts ||
      (change == PhaseMachine::Change::kLawTakesOver && phases_.phase() == SessionPhase::kExercising)) {
    path_start_lag_ = lag_;
  } else if (change == PhaseMachine::Change::kCameraLost) {
    q_hold_ = state.q;
  }
  const ControlInput in = control_input(state, T_hat);
  if (change == PhaseMachine::Change::kLawTakesOver) {
    controller_->reset(in, model_);
  }
  if (phases_.law_active() && supervisor_.state() == SafetyState::kRunning) {
    check_tracking(t, in, T_hat);
    check_encoders(t, in);
  }

  Vector7 command = Vector7::Zero();
  ControlStatus status = ControlStatus::kOk;
  if (phases_.law_active()) {
    status = controller_->update(in, model_, command);
  } else {
    command = hold_torque(state);
  }
  const Vector7 sent = supervisor_.filter(state, command, status == ControlStatus::kOk && !adaptation_fault_);
  if (observer_) {
    observer_->drive(model_.mass_matrix(), model_.bias(observer_->velocity()), sent);
  }
  sent_previous_ = sent;
  if (supervisor_.state() == SafetyState::kBraking) {
    driver.engage_brakes();  // a sensor fault: no hold on a reading that cannot be trusted
  }
  driver.write(sent);

  Vector5 gamma = model_.gamma();
  const bool applied = supervisor_.state() == SafetyState::kRunning && sent == command;
  if (phases_.law_active() && controller_->adapt(in, model_, applied, gamma) != ControlStatus::kOk) {
    adaptation_fault_ = true;
    gamma = model_.gamma();
  }
  mailbox.publish({t, model_.T_cam_tool()});  // the tracker's prior: this tick's prediction
  fill_record(in, T_hat, command, sent, record);
  record.gamma_hat = gamma;
  model_.set_gamma(gamma);  // the adaptation's one write, for the next tick
}

// With an observer, every law, the hold and the supervisor read its velocity, not the driver's. A
// repeated state (none arrived this tick: a live link's stale tick) is no measurement, and the
// observer only predicts; a recording keeps which ticks had one (joints/data.csv's `fresh`), so a
// replay sees what the loop saw. Without one, the driver's velocity and its difference per tick.
void SessionTick::estimate_joint_motion(double t, core::RobotState& state) noexcept {
  if (observer_) {
    observer_->update(t, state.q, state.fresh);
    state.dq = observer_->velocity();
    ddq_ = observer_->acceleration();
    return;
  }
  ddq_ = ticks_ > 0 ? Vector7((state.dq - dq_previous_) / config_.dt) : Vector7::Zero();
  dq_previous_ = state.dq;
}

// The task's clock follows the supervisor's pause: its rate ramps to 0 over pause_ramp_time (the
// reference decelerates and stands still: the law holds the arm where the reference stopped) and
// back to 1 on resume. The reference's derivatives scale with it (d/dt r(τ(t)) = ṙ… below).
void SessionTick::advance_task_clock(double t) noexcept {
  const double dt = std::isnan(last_t_) ? 0.0 : t - last_t_;
  last_t_ = t;
  const double target = supervisor_.paused() && supervisor_.state() == SafetyState::kRunning ? 0.0 : 1.0;
  const double step = config_.pause_ramp_time > 0.0 ? dt / config_.pause_ramp_time : 1.0;
  const double before = rate_;
  rate_ = target < rate_ ? std::max(target, rate_ - step) : std::min(target, rate_ + step);
  rate_dot_ = dt > 0.0 ? (rate_ - before) / dt : 0.0;
  const double grew = (1.0 - 0.5 * (rate_ + before)) * dt;  // exactly 0 while the rate stays 1
  if (grew != 0.0) {
    lag_ += grew;
    lag_changed_at_ = t;
  }
  lag_history_[static_cast<std::size_t>(ticks_ % kLagHistory)] = {t, lag_};
  ++ticks_;
}

// The lag at an earlier loop time (a camera sample's capture): this tick's when it has not changed
// since; else the newest of the last kLagHistory ticks at or before it (ticks need not be evenly
// spaced: live ones are late, replayed ones the recording's), the oldest kept for an older one.
double SessionTick::lag_at(double t_past) const noexcept {
  if (t_past >= lag_changed_at_) {
    return lag_;
  }
  const std::int64_t oldest = std::max<std::int64_t>(0, ticks_ - kLagHistory);
  for (std::int64_t k = ticks_ - 1; k >= oldest; --k) {
    const LagSample& s = lag_history_[static_cast<std::size_t>(k % kLagHistory)];
    if (s.t <= t_past) {
      return s.lag;
    }
  }
  return ticks_ > 0 ? lag_history_[static_cast<std::size_t>(oldest % kLagHistory)].lag : 0.0;
}

double SessionTick::progress(double t) const noexcept {
  return std::clamp((t - lag_) / (joint_end_ + config_.dt), 0.0, 1.0);
}

bool SessionTick::tracking(double t) const noexcept {
  if (phases_.phase() != SessionPhase::kExercising || rate_ == 0.0) {
    return false;  // the reference stands still: no path, or paused for resistance
  }
  const double path_t0 = task_.is_cartesian() ? phases_.exercise_start() - path_start_lag_ : 0.0;
  return t - lag_ - path_t0 <= task_.duration();
}

bool SessionTick::finished(double t) const noexcept {
  if (supervisor_.state() == SafetyState::kHolding || supervisor_.state() == SafetyState::kBraking) {
    return false;  // the stop sequence runs to its end
  }
  if (!task_.is_cartesian()) {
    return t - lag_ >= joint_end_ - 0.5 * config_.dt;  // the loop's count of ticks, unpaused, ends here too
  }
  return phases_.finished(t, t - lag_ - (phases_.exercise_start() - path_start_lag_));
}

// The tracking-error bound: measured against the reference the law follows, in its own space.
void SessionTick::check_tracking(double t, const ControlInput& in, const Isometry3& T_hat) noexcept {
  const SupervisorLimits& limits = supervisor_.limits();
  if (task_.is_cartesian()) {
    const double e = (in.cartesian_reference.x - T_hat.translation()).norm();
    if (e > limits.tracking_error_cartesian) {
      supervisor_.request_stop(t, SafetyEventKind::kTrackingError, -1, e, limits.tracking_error_cartesian);
    }
    return;
  }
  int joint = 0;
  const double e = (in.joint_reference.q - in.state.q).cwiseAbs().maxCoeff(&joint);
  if (e > limits.tracking_error_joint) {
    supervisor_.request_stop(t, SafetyEventKind::kTrackingError, joint, e, limits.tracking_error_joint);
  }
}

// Encoder plausibility: a joint whose reading has not changed by a single count while its
// reference moved `stall_reference` is not being measured (a stuck encoder, whose law would push
// the real joint on to close an error it cannot see) or cannot move (blocked): either way the
// stop must not rely on that reading, so it brakes. Joint tasks, whose reference is per joint.
void SessionTick::check_encoders(double t, const ControlInput& in) noexcept {
  if (task_.is_cartesian()) {
    return;
  }
  if (!in.state.fresh) {
    return;  // no state arrived this tick: a repeated reading says nothing (the link's watchdog does)
  }
  const Vector7& limit = supervisor_.limits().stall_reference;
  for (int j = 0; j < core::kDof; ++j) {
    const double q = in.state.q[j];
    if (q != last_reading_[j]) {  // a new count (or the first reading): NaN never equals
      last_reading_[j] = q;
      reference_at_reading_[j] = in.joint_reference.q[j];
      continue;
    }
    const double moved = std::abs(in.joint_reference.q[j] - reference_at_reading_[j]);
    if (moved > limit[j]) {
      supervisor_.request_stop(t, SafetyEventKind::kSensorFault, j, moved, limit[j]);
      return;
    }
  }
}

ControlInput SessionTick::control_input(const core::RobotState& state, const Isometry3& T_hat) const noexcept {
  ControlInput in;
  in.state = state;
  in.ddq = ddq_;
  in.tau_sent = sent_previous_;
  in.dt = config_.dt;
  in.T_cam_tool = T_hat;
  in.camera.anchor = fusion_.anchor();
  if (!task_.is_cartesian()) {
    const TrajectorySample r = task_.joint_sample(state.t - lag_);
    in.joint_reference = {r.q, rate_ * r.dq, rate_ * rate_ * r.ddq + rate_dot_ * r.dq};
    return in;
  }
  in.joint_reference.q = q_hold_;
  CartesianReference& ref = in.cartesian_reference;
  ref.x = x0_;
  ref.R = R0_;
  // The path's own time: the task's clock since the path started.
  const double path_t0 = phases_.exercise_start() - path_start_lag_;
  const bool exercising = phases_.phase() == SessionPhase::kExercising;
  // The path's offsets are in the base frame (the patient's); the calibration's rotation maps
  // them into the camera frame, once, here.
  const Matrix3 R = model_.T_cam_base().linear();
  if (exercising) {
    const PathSample<3> p = task_.path_sample(state.t - lag_ - path_t0);
    ref.x = x0_ + R * p.q;
    ref.dx = rate_ * (R * p.dq);
    ref.ddx = R * (rate_ * rate_ * p.ddq + rate_dot_ * p.dq);
  }
  // Where the reference was when the camera captured its last measurement: the camera's own
  // error, which (unlike the fused one) does not move when γ̂ does.
  in.camera.x_reference = x0_;
  if (exercising && in.camera.anchor != nullptr && in.camera.anchor->t_capture > phases_.exercise_start()) {
    const double t_capture = in.camera.anchor->t_capture;
    in.camera.x_reference += R * task_.path_sample(t_capture - lag_at(t_capture) - path_t0).q;
  }
  return in;
}

Vector7 SessionTick::hold_torque(const core::RobotState& s) const noexcept {
  return kinematics::gravity_torque(model_.model(), model_.frames()) + config_.hold_kp.cwiseProduct(q_hold_ - s.q) -
         config_.hold_kd.cwiseProduct(s.dq);
}

void SessionTick::fill_record(const ControlInput& in, const Isometry3& T_hat, const Vector7& command,
                              const Vector7& sent, TickRecord& r) const noexcept {
  r.t = in.state.t;
  r.phase = phases_.phase();
  r.safety = supervisor_.state();
  r.fusion = fusion_.state();
  r.q_ref = in.joint_reference.q;
  r.dq_ref = in.joint_reference.dq;
  r.q = in.state.q;
  r.dq = in.state.dq;
  r.fresh = in.state.fresh;
  r.tau_command = command;
  r.tau_sent = sent;
  r.R_ref = in.cartesian_reference.R;
  r.x_measured = T_hat.translation();
  if (task_.is_cartesian()) {
    r.x_ref = in.cartesian_reference.x;
  } else {
    // A joint task's reference is in joint space; its positions are logged in the base frame:
    // where the loop believes the tool is (the fused camera once it has seen the hand, the
    // encoders through the model before).
    r.x_ref = Vector3::Constant(std::numeric_limits<double>::quiet_NaN());
    r.x_measured = in.camera.anchor != nullptr ? Vector3(model_.T_cam_base().inverse() * T_hat.translation())
                                               : Vector3(model_.frames().T_base_tool.translation());
  }
  const AdaptiveDiagnostics d = controller_->diagnostics();
  r.H_hat = d.H_hat;
  r.eps_hat = d.eps_hat;
  r.prediction_error = d.prediction_error;
  r.resistance = supervisor_.resistance();
  r.tracking = tracking(in.state.t);
  r.task_rate = rate_;
  r.paused = supervisor_.paused();
}

}  // namespace exoservo::control
