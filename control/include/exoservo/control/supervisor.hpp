// Safety supervisor, first version. Sits between every controller and the driver. Each tick it
// checks the measured state and the command: joint workspace (with a margin), joint speed, torque
// above the limit, NaN/inf anywhere; it saturates and rate-limits the torque it passes on. A
// violation stops the exercise safely: hold (nominal gravity compensation plus damping) for a
// while, then kStopped, at which the session ends (`run` brakes the robot; a tick after it would
// send zero torque); the violation is recorded as an event. Real-time safe.
#pragma once

#include <array>
#include <cstddef>
#include <limits>

#include "exoservo/control/patient_envelope.hpp"
#include "exoservo/control/resistance_monitor.hpp"
#include "exoservo/control/session_states.hpp"
#include "exoservo/core/types.hpp"
#include "exoservo/kinematics/forward_kinematics.hpp"
#include "exoservo/kinematics/robot_model.hpp"

namespace exoservo::control {

using core::Vector7;

struct SupervisorLimits {
  double workspace_margin = core::deg_to_rad(1.0);  ///< stop this close to a Table 2 limit, rad
  double velocity_fraction = 1.0;                   ///< of each joint's max_velocity
  double torque_rate = 2000.0;                      ///< N·m/s per joint (0.5 ms tick: 1 N·m per tick)
  /// A command above the torque limit is clipped to it. The exercise stops when a joint's command
  /// stays above the limit for `torque_trip_time` (the controller has lost authority: a real
  /// drive's I²t protection would trip), or at once when it exceeds `torque_trip_factor` × limit.
  double torque_trip_time = 0.05;
  double torque_trip_factor = 3.0;
  double hold_damping = 2.0;  ///< N·m·s/rad while holding
  double hold_time = 1.0;     ///< s of hold before zero torque
  /// While the law runs, the reference may be this far from where the loop measures the arm:
  /// beyond it the exercise stops (the arm is not following, whatever the reason), rad / m.
  double tracking_error_joint = core::deg_to_rad(10.0);
  double tracking_error_cartesian = 0.05;
  /// Encoder plausibility: while the law runs, a joint whose reading has not changed at all while
  /// its reference moved this far has a stuck sensor, or is blocked (rad, per joint). Far above
  /// any encoder's resolution (the ETS-MARSE's Hall counts: 0.04–0.12°) and above the stick-slip
  /// lag friction gives a joint that is measured (the shipped exercises under pid, ctc and smc:
  /// at most 1.1° on joints 1–4, 2.6° on the light, friction-dominated wrist and forearm joints
  /// 5–7; docs/safety.md, docs/experiments/stall_lag.sh); far below the tracking-error bound.
  Vector7 stall_reference = (Vector7() << 2, 2, 2, 2, 5, 5, 5).finished() * (core::kPi / 180.0);
  /// Drive plausibility: the torque the robot reports applying may differ from what was sent by
  /// one tick's rate limit (the drives' lag and the one-tick delay) plus this fraction of the
  /// joint's rating; beyond that for `drive_mismatch_time` the drive is not doing what it is told
  /// (a current limit, a failing amplifier, the robot's own protection) and the exercise brakes.
  double drive_mismatch_fraction = 0.2;
  double drive_mismatch_time = 0.02;
  /// Sustained resistance (a patient pushing against the motion, a spastic catch): pause, resume
  /// once it subsides (resistance_monitor.hpp).
  ResistanceLimits resistance;
};

struct SafetyEvent {
  double t = 0.0;
  SafetyEventKind kind = SafetyEventKind::kNonFinite;
  int joint = -1;      ///< 0..6, −1 when not joint-specific
  double value = 0.0;  ///< the offending value (rad, rad/s, N·m)
  double limit = 0.0;
};

class SafetySupervisor {
 public:
  /// `nominal` supplies torque and speed limits, the gravity model for the hold and the dynamics
  /// the resistance estimate is taken on (give it the drives' armature: kinematics::
  /// with_armature_of; the controllers' link-only model leaves it out, and at a fast exercise's
  /// accelerations the rotor inertia is most of what joints 1 and 2 would otherwise leave
  /// unexplained); `envelope` narrows the workspace and speeds to what the patient is allowed
  /// (check_envelope first).
  SafetySupervisor(kinematics::RobotModel nominal, SupervisorLimits limits, const PatientEnvelope& envelope = {});

  /// The torque to send this tick, given the measured state and the controller's command.
  /// `command_ok` false (a controller fault) stops like any violation.
  Vector7 filter(const core::RobotState& state, const Vector7& command, bool command_ok) noexcept;

  /// The tracking-error bound, in the reference's own space, while the law runs: the arm not
  /// following its reference (whatever the reason) stops the exercise. A joint task's worst joint
  /// against tracking_error_joint; a Cartesian task's hand (the fused estimate, camera frame)
  /// against tracking_error_cartesian.
  void check_joint_tracking(double t, const Vector7& q_reference, const Vector7& q) noexcept;
  void check_hand_tracking(double t, const core::Vector3& x_reference, const core::Vector3& x) noexcept;
  /// Encoder plausibility (joint tasks, while the law runs): a joint whose reading has not changed
  /// by a single count while its reference moved stall_reference is not being measured (a stuck
  /// encoder, whose law would push the real joint on to close an error it cannot see) or cannot
  /// move (blocked): either way the stop must not rely on that reading, so it brakes. A repeated
  /// state (none arrived this tick: RobotState::fresh false) says nothing; the link's watchdog does.
  void check_encoders(double t, const core::RobotState& state, const Vector7& q_reference) noexcept;

  /// Stops the exercise from outside the tick (an operator's stop, a lost link) as a violation
  /// does: the hold, then zero torque. Real-time safe; call between ticks on the loop's thread.
  void request_stop(double t, SafetyEventKind cause, int joint = -1, double value = 0.0, double limit = 0.0) noexcept {
    trip({t, cause, joint, value, limit});
  }
  const SupervisorLimits& limits() const noexcept { return limits_; }

  SafetyState state() const noexcept { return state_; }
  bool stopped() const noexcept { return state_ != SafetyState::kRunning; }
  /// Events in order; at most kMaxEvents are kept (the rest are counted). The last slot is kept for
  /// an event that stops the session: pauses and resumes never take it.
  static constexpr std::size_t kMaxEvents = 16;
  std::size_t event_count() const noexcept { return events_recorded_; }
  const SafetyEvent& event(std::size_t i) const noexcept { return events_[i]; }
  std::size_t events_dropped() const noexcept { return events_dropped_; }
  /// The exercise is paused for resistance: the tick holds its reference still (never once stopped).
  bool paused() const noexcept { return resistance_.paused() && state_ == SafetyState::kRunning; }
  /// The resistance estimate ρ (resistance_monitor.hpp), N·m.
  const Vector7& resistance() const noexcept { return resistance_.estimate(); }
  /// Counts of ticks where the command was clipped by the torque limit or the rate limit.
  std::size_t saturated_ticks() const noexcept { return saturated_ticks_; }

 private:
  void trip(const SafetyEvent& event) noexcept;
  void note(const SafetyEvent& event) noexcept;  // an event that does not stop the session
  void check_resistance(const core::RobotState& s) noexcept;
  Vector7 limit(const Vector7& wanted) noexcept;

  kinematics::RobotModel nominal_;
  SupervisorLimits limits_;
  Vector7 max_torque_;
  Vector7 max_velocity_;
  Vector7 lower_;
  Vector7 upper_;
  double max_hand_speed_;  // m/s (the patient's envelope; infinite: unchecked)
  Vector7 last_ = Vector7::Zero();  // torque sent last tick
  double last_tick_time_ = 0.0;
  double dt_ = 0.0;
  bool first_ = true;
  SafetyState state_ = SafetyState::kRunning;
  double hold_started_ = 0.0;
  std::array<SafetyEvent, kMaxEvents> events_{};
  std::size_t events_recorded_ = 0;
  std::size_t events_dropped_ = 0;
  std::size_t saturated_ticks_ = 0;
  Vector7 over_limit_since_ = Vector7::Constant(-1.0);  // time each joint went above its limit, −1: not
  Vector7 mismatch_since_ = Vector7::Constant(-1.0);    // time each drive began to differ, −1: not
  kinematics::Frames frames_;
  ResistanceMonitor resistance_;
  // Encoder plausibility: each joint's last reading and its reference when that reading first
  // appeared. NaN: not yet seen.
  Vector7 last_reading_ = Vector7::Constant(std::numeric_limits<double>::quiet_NaN());
  Vector7 reference_at_reading_ = Vector7::Zero();
};

}  // namespace exoservo::control

namespace exoservo::core {
class ConfigNode;
}

namespace exoservo::control {

/// Reads the `supervisor:` section of a session file.
SupervisorLimits parse_supervisor_limits(const core::ConfigNode& node);

}  // namespace exoservo::control
