#include "exoservo/control/supervisor.hpp"

#include <algorithm>
#include <cmath>

#include "exoservo/kinematics/dynamics.hpp"
#include "exoservo/kinematics/jacobian.hpp"

namespace exoservo::control {

const char* to_string(SafetyEventKind kind) noexcept {
  switch (kind) {
    case SafetyEventKind::kWorkspace:
      return "workspace";
    case SafetyEventKind::kVelocity:
      return "velocity";
    case SafetyEventKind::kTorqueLimit:
      return "torque_limit";
    case SafetyEventKind::kNonFinite:
      return "non_finite";
    case SafetyEventKind::kControllerFault:
      return "controller_fault";
    case SafetyEventKind::kTrackingError:
      return "tracking_error";
    case SafetyEventKind::kOperatorStop:
      return "operator_stop";
    case SafetyEventKind::kCommunication:
      return "communication";
    case SafetyEventKind::kSensorFault:
      return "sensor_fault";
    case SafetyEventKind::kActuatorFault:
      return "actuator_fault";
    case SafetyEventKind::kResistancePause:
      return "resistance_pause";
    case SafetyEventKind::kResumed:
      return "resumed";
    case SafetyEventKind::kResistanceStop:
      return "resistance_stop";
  }
  return "unknown";
}

bool stops_session(SafetyEventKind kind) noexcept {
  return kind != SafetyEventKind::kResistancePause && kind != SafetyEventKind::kResumed;
}

const char* to_string(SafetyState state) noexcept {
  switch (state) {
    case SafetyState::kRunning:
      return "running";
    case SafetyState::kHolding:
      return "holding";
    case SafetyState::kBraking:
      return "braking";
    case SafetyState::kStopped:
      return "stopped";
  }
  return "unknown";
}

SafetySupervisor::SafetySupervisor(kinematics::RobotModel nominal, SupervisorLimits limits,
                                   const PatientEnvelope& envelope)
    : nominal_(std::move(nominal)),
      limits_(limits),
      max_hand_speed_(envelope.max_hand_speed),
      resistance_(limits.resistance) {
  for (int j = 0; j < core::kDof; ++j) {
    const auto& l = nominal_.joints[static_cast<std::size_t>(j)].limits;
    max_torque_[j] = l.max_torque;
    max_velocity_[j] = std::min(l.max_velocity * limits_.velocity_fraction, envelope.max_velocity[j]);
    // The patient's range where it is narrower than the robot's workspace less its margin.
    lower_[j] = std::max(l.lower + limits_.workspace_margin, envelope.lower[j]);
    upper_[j] = std::min(l.upper - limits_.workspace_margin, envelope.upper[j]);
  }
}

void SafetySupervisor::note(const SafetyEvent& event) noexcept {
  const std::size_t room = stops_session(event.kind) ? kMaxEvents : kMaxEvents - 1;
  if (events_recorded_ < room) {
    events_[events_recorded_++] = event;
  } else {
    ++events_dropped_;
  }
}

void SafetySupervisor::trip(const SafetyEvent& event) noexcept {
  note(event);
  const bool brake = event.kind == SafetyEventKind::kSensorFault || event.kind == SafetyEventKind::kActuatorFault;
  if (state_ == SafetyState::kRunning || (brake && state_ == SafetyState::kHolding)) {
    state_ = brake ? SafetyState::kBraking : SafetyState::kHolding;
    hold_started_ = event.t;
  }
}

// Sustained resistance pauses the exercise (the tick holds its reference still), its end resumes
// it; a resistance that outlasts the pause budget stops the session like any violation.
void SafetySupervisor::check_resistance(const core::RobotState& s) noexcept {
  const ResistanceLimits& r = limits_.resistance;
  switch (resistance_.update(nominal_, s)) {
    case ResistanceMonitor::Change::kNone:
      break;
    case ResistanceMonitor::Change::kPause:
      note({s.t, SafetyEventKind::kResistancePause, resistance_.joint(), resistance_.value(),
            r.threshold[resistance_.joint()]});
      break;
    case ResistanceMonitor::Change::kResume:
      note({s.t, SafetyEventKind::kResumed, -1, resistance_.last_pause(), r.resume_time});
      break;
    case ResistanceMonitor::Change::kExhausted:
      trip({s.t, SafetyEventKind::kResistanceStop, resistance_.joint(), resistance_.value(), r.pause_budget});
      break;
  }
}

// Saturation at the actuator limit, then at most torque_rate·dt of change per tick (none at the
// first tick, whose dt is 0: it sends what the robot applies, the soft start).
Vector7 SafetySupervisor::limit(const Vector7& wanted) noexcept {
  const Vector7 saturated = wanted.cwiseMax(-max_torque_).cwiseMin(max_torque_);
  const double step = limits_.torque_rate * std::max(dt_, 0.0);
  const Vector7 out =
      last_ + (saturated - last_).cwiseMax(Vector7::Constant(-step)).cwiseMin(Vector7::Constant(step));
  if (out != wanted) {
    ++saturated_ticks_;
  }
  return out;
}

Vector7 SafetySupervisor::filter(const core::RobotState& s, const Vector7& command, bool command_ok) noexcept {
  const double dt = first_ ? 0.0 : s.t - last_tick_time_;
  last_tick_time_ = s.t;
  dt_ = dt;
  const bool state_finite = s.q.allFinite() && s.dq.allFinite() && std::isfinite(s.t);
  if (first_) {
    // Soft start: the first torque is what the robot applies now (its own hold, or nothing), and
    // the rate limit ramps from there: no step at the start of a session.
    last_ = s.tau.allFinite() ? Vector7(s.tau.cwiseMax(-max_torque_).cwiseMin(max_torque_)) : Vector7::Zero();
  }

  if (state_ == SafetyState::kRunning) {
    if (!state_finite || !command.allFinite()) {
      trip({s.t, SafetyEventKind::kNonFinite, -1, 0.0, 0.0});
    } else if (!command_ok) {
      trip({s.t, SafetyEventKind::kControllerFault, -1, 0.0, 0.0});
    } else {
      for (int j = 0; j < core::kDof && state_ == SafetyState::kRunning; ++j) {
        if (s.q[j] < lower_[j] || s.q[j] > upper_[j]) {
          trip({s.t, SafetyEventKind::kWorkspace, j, s.q[j], s.q[j] < lower_[j] ? lower_[j] : upper_[j]});
        } else if (std::abs(s.dq[j]) > max_velocity_[j]) {
          trip({s.t, SafetyEventKind::kVelocity, j, s.dq[j], max_velocity_[j]});
        } else if (std::abs(command[j]) > limits_.torque_trip_factor * max_torque_[j]) {
          trip({s.t, SafetyEventKind::kTorqueLimit, j, command[j], max_torque_[j]});
        } else if (std::abs(command[j]) > max_torque_[j]) {
          if (over_limit_since_[j] < 0.0) {
            over_limit_since_[j] = s.t;
          } else if (s.t - over_limit_since_[j] >= limits_.torque_trip_time) {
            trip({s.t, SafetyEventKind::kTorqueLimit, j, command[j], max_torque_[j]});
          }
        } else {
          over_limit_since_[j] = -1.0;
        }
        // The drive: last tick's torque as the robot reports applying it, against what was sent.
        const double mismatch = std::abs(s.tau[j] - last_[j]);
        const double allowed = limits_.torque_rate * dt + limits_.drive_mismatch_fraction * max_torque_[j];
        if (!s.fresh) {
          // A repeated state reports an old torque: neither evidence for nor against the drive.
        } else if (first_ || !(mismatch > allowed)) {
          mismatch_since_[j] = -1.0;
        } else if (mismatch_since_[j] < 0.0) {
          mismatch_since_[j] = s.t;
        } else if (s.t - mismatch_since_[j] >= limits_.drive_mismatch_time && state_ == SafetyState::kRunning) {
          trip({s.t, SafetyEventKind::kActuatorFault, j, s.tau[j] - last_[j], allowed});
        }
      }
      if (state_ == SafetyState::kRunning && s.fresh) {
        // ρ on the torque sent last tick (after saturation and the rate limit), which the drive
        // check above holds the robot's report to: known exactly wherever the loop runs, so that
        // a replay, which has no report of the drive's, decides the same pauses.
        core::RobotState sent = s;
        sent.tau = last_;
        check_resistance(sent);
      }
      if (state_ == SafetyState::kRunning && std::isfinite(max_hand_speed_)) {
        // The hand's speed through the nominal model (the patient's envelope).
        kinematics::forward_kinematics(nominal_, s.q, frames_);
        const double speed = (kinematics::tool_jacobian(frames_).topRows<3>() * s.dq).norm();
        if (speed > max_hand_speed_) {
          trip({s.t, SafetyEventKind::kVelocity, -1, speed, max_hand_speed_});
        }
      }
    }
  }

  Vector7 wanted = Vector7::Zero();
  if (state_ == SafetyState::kRunning) {
    wanted = command;
  } else if (state_ == SafetyState::kHolding && state_finite) {
    // Hold: the nominal model carries the arm's weight while damping brings it to rest.
    kinematics::forward_kinematics(nominal_, s.q, frames_);
    wanted = kinematics::gravity_torque(nominal_, frames_) - limits_.hold_damping * s.dq;
    if (s.t - hold_started_ >= limits_.hold_time) {
      state_ = SafetyState::kStopped;
      wanted.setZero();
    }
  } else if (state_ == SafetyState::kBraking && s.t - hold_started_ >= limits_.hold_time) {
    state_ = SafetyState::kStopped;  // braking: zero torque (rate-limited below) for hold_time
  }
  if (!wanted.allFinite()) {
    wanted.setZero();
  }
  Vector7 out = limit(wanted);
  if (!out.allFinite()) {
    out.setZero();
  }
  last_ = out;
  first_ = false;
  return out;
}

void SafetySupervisor::check_joint_tracking(double t, const Vector7& q_reference, const Vector7& q) noexcept {
  int joint = 0;
  const double e = (q_reference - q).cwiseAbs().maxCoeff(&joint);
  if (e > limits_.tracking_error_joint) {
    request_stop(t, SafetyEventKind::kTrackingError, joint, e, limits_.tracking_error_joint);
  }
}

void SafetySupervisor::check_hand_tracking(double t, const core::Vector3& x_reference,
                                           const core::Vector3& x) noexcept {
  const double e = (x_reference - x).norm();
  if (e > limits_.tracking_error_cartesian) {
    request_stop(t, SafetyEventKind::kTrackingError, -1, e, limits_.tracking_error_cartesian);
  }
}

void SafetySupervisor::check_encoders(double t, const core::RobotState& state, const Vector7& q_reference) noexcept {
  if (!state.fresh) {
    return;
  }
  const Vector7& limit = limits_.stall_reference;
  for (int j = 0; j < core::kDof; ++j) {
    const double q = state.q[j];
    if (q != last_reading_[j]) {  // a new count (or the first reading): NaN never equals
      last_reading_[j] = q;
      reference_at_reading_[j] = q_reference[j];
      continue;
    }
    const double moved = std::abs(q_reference[j] - reference_at_reading_[j]);
    if (moved > limit[j]) {
      request_stop(t, SafetyEventKind::kSensorFault, j, moved, limit[j]);
      return;
    }
  }
}

}  // namespace exoservo::control
