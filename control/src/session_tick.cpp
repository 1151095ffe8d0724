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
      clock_(config.pause_ramp_time),
      reference_(task_.rest()),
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
  // 1. The driver's state, the joints' motion, the link, the camera's measurements.
  core::RobotState state = driver.read();
  state.t = t;
  estimate_joint_motion(t, state);
  if (!driver.link_ok() && supervisor_.state() == SafetyState::kRunning) {
    supervisor_.request_stop(t, SafetyEventKind::kCommunication);  // the communication watchdog
  }
  take_measurements(t, mailbox, recorder);
  clock_.advance(t, supervisor_.paused());
  fusion_.record(t, state.q, state.dq);
  // 2. The tick's one forward-kinematics pass; 3. the fused hand pose.
  model_.evaluate(state.q);
  const Isometry3 T_hat = fusion_.estimate(t, model_);

  // 4. The phase; 5. the reference for it.
  const PhaseMachine::Change change = phases_.advance(t, fusion_.state());
  reference_.on_change(change, phases_.phase(), T_hat, state.q, clock_.lag());
  const ControlInput in = control_input(state, T_hat);
  if (change == PhaseMachine::Change::kLawTakesOver) {
    controller_->reset(in, model_);
  }

  // 6. The supervisor's checks, the law (or the hold), the supervisor's filter, the driver.
  check_arm(t, in, T_hat);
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

  // 7. The adaptation, after the command has gone.
  Vector5 gamma = model_.gamma();
  const bool applied = supervisor_.state() == SafetyState::kRunning && sent == command;
  if (phases_.law_active() && controller_->adapt(in, model_, applied, gamma) != ControlStatus::kOk) {
    adaptation_fault_ = true;
    gamma = model_.gamma();
  }
  // 8. The tracker's prior, the record, γ̂ for the next tick.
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
  ddq_ = clock_.ticks() > 0 ? Vector7((state.dq - dq_previous_) / config_.dt) : Vector7::Zero();
  dq_previous_ = state.dq;
}

double SessionTick::progress(double t) const noexcept {
  return std::clamp((t - clock_.lag()) / (joint_end_ + config_.dt), 0.0, 1.0);
}

bool SessionTick::tracking(double t) const noexcept {
  if (phases_.phase() != SessionPhase::kExercising || clock_.rate() == 0.0) {
    return false;  // the reference stands still: no path, or paused for resistance
  }
  return t - clock_.lag() - reference_.path_t0(task_, phases_) <= task_.duration();
}

bool SessionTick::finished(double t) const noexcept {
  if (supervisor_.state() == SafetyState::kHolding || supervisor_.state() == SafetyState::kBraking) {
    return false;  // the stop sequence runs to its end
  }
  if (!task_.is_cartesian()) {
    return t - clock_.lag() >= joint_end_ - 0.5 * config_.dt;  // the loop's count of ticks, unpaused, ends here too
  }
  return phases_.finished(t, t - clock_.lag() - reference_.path_t0(task_, phases_));
}

// Step 6's checks, while the law runs: the tracking-error bound in the reference's own space, and
// a joint task's encoder plausibility (the supervisor's, docs/safety.md).
void SessionTick::check_arm(double t, const ControlInput& in, const Isometry3& T_hat) noexcept {
  if (!phases_.law_active() || supervisor_.state() != SafetyState::kRunning) {
    return;
  }
  if (task_.is_cartesian()) {
    supervisor_.check_hand_tracking(t, in.cartesian_reference.x, T_hat.translation());
    return;
  }
  supervisor_.check_joint_tracking(t, in.joint_reference.q, in.state.q);
  supervisor_.check_encoders(t, in.state, in.joint_reference.q);
}

ControlInput SessionTick::control_input(const core::RobotState& state, const Isometry3& T_hat) const noexcept {
  ControlInput in;
  in.state = state;
  in.ddq = ddq_;
  in.tau_sent = sent_previous_;
  in.dt = config_.dt;
  in.T_cam_tool = T_hat;
  in.camera.anchor = fusion_.anchor();
  reference_.fill(in, task_, phases_, clock_, model_.T_cam_base().linear());
  return in;
}

Vector7 SessionTick::hold_torque(const core::RobotState& s) const noexcept {
  return kinematics::gravity_torque(model_.model(), model_.frames()) + config_.hold_kp.cwiseProduct(reference_.q_hold() - s.q) -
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
  r.task_rate = clock_.rate();
  r.paused = supervisor_.paused();
}

}  // namespace exoservo::control
