#include "exoservo/control/resistance_monitor.hpp"

#include <cmath>

#include "exoservo/kinematics/dynamics.hpp"

namespace exoservo::control {

ResistanceMonitor::Change ResistanceMonitor::update(const kinematics::RobotModel& nominal,
                                                    const core::RobotState& s) noexcept {
  if (!s.q.allFinite() || !s.dq.allFinite() || !s.tau.allFinite() || !std::isfinite(s.t)) {
    return Change::kNone;  // the supervisor stops on a non-finite state; nothing to learn from it
  }
  if (!started_) {
    started_ = true;
    last_t_ = s.t;
    q_f_ = s.q;
    dq_f_ = s.dq;
    tau_f_ = s.tau;
    t_start_ = s.t;
    return Change::kNone;
  }
  const double dt = s.t - last_t_;
  if (!(dt > 0.0)) {
    return Change::kNone;
  }
  last_t_ = s.t;
  const double T = 1.0 / (2.0 * core::kPi * limits_.cutoff_hz);
  const double a = 1.0 - std::exp(-dt / T);
  q_f_ += a * (s.q - q_f_);
  tau_f_ += a * (s.tau - tau_f_);
  const Vector7 ddq_f = (s.dq - dq_f_) * (a / dt);  // the filtered velocity's change this tick, per second
  dq_f_ += a * (s.dq - dq_f_);
  // The filters start from the first sample, the acceleration's from zero: until they have
  // settled (five time constants, 0.27 s at 3 Hz) ρ would show their start, not the arm.
  if (s.t - t_start_ < 5.0 * T) {
    return Change::kNone;
  }
  // The estimate at its own rate (a tick's worth of slack, so that 2 kHz states give every 4th).
  if (s.t - last_estimate_t_ < limits_.period - 0.5 * dt) {
    return Change::kNone;
  }
  last_estimate_t_ = s.t;
  // Newton–Euler on the filtered signals, not the raw ones: the second difference of encoder
  // counts is noise, and the decision's time scale (sustain_time) is 0.15 s.
  kinematics::forward_kinematics(nominal, q_f_, frames_);
  rho_ = tau_f_ - kinematics::inverse_dynamics(nominal, frames_, dq_f_, ddq_f);
  return decide(s.t);
}

ResistanceMonitor::Change ResistanceMonitor::decide(double t) noexcept {
  const Vector7 ratio = rho_.cwiseAbs().cwiseQuotient(limits_.threshold);
  int joint = 0;
  const double worst = ratio.maxCoeff(&joint);
  // Some joint above its threshold, or none: a change that lasts less than glitch_time is no
  // change (an encoder count flipping under the hold turns, through the filtered acceleration,
  // into a few N·m for 10–20 ms; a patient's push may dip for as long). The level changes once
  // the other side has held for glitch_time, and dates from when it began.
  const bool above = worst > 1.0;
  if (!decided_) {
    decided_ = true;
    above_ = above;
    above_since_ = t;
    level_since_ = t;
  } else if (above != above_) {
    above_ = above;
    above_since_ = t;
  }
  if (above_ != resisting_ && t - above_since_ >= limits_.glitch_time) {
    resisting_ = above_;
    level_since_ = above_since_;
  }
  if (!paused_) {
    // Above now, and resisting (brief dips aside) for sustain_time.
    if (!(resisting_ && above_ && t - level_since_ >= limits_.sustain_time)) {
      return Change::kNone;
    }
    joint_ = joint;
    value_ = rho_[joint];
    if (used_ >= limits_.pause_budget) {
      return Change::kExhausted;
    }
    paused_ = true;
    pause_start_ = t;
    return Change::kPause;
  }
  if (used_ + (t - pause_start_) > limits_.pause_budget) {
    paused_ = false;
    used_ = limits_.pause_budget;
    return Change::kExhausted;
  }
  // Below now, and subsided (brief spikes aside) for resume_time.
  if (!(!resisting_ && !above_ && t - level_since_ >= limits_.resume_time)) {
    return Change::kNone;
  }
  paused_ = false;
  last_pause_ = t - pause_start_;
  used_ += last_pause_;
  return Change::kResume;
}

}  // namespace exoservo::control
