// The one tick body of every session (`sim`, `replay` and `run`; session::make_session_tick builds
// it). Each tick, in order:
//   1. read the driver; the joints' velocity and acceleration from its counts (the observer); take the camera's measurements from the mailbox into the fusion;
//   2. evaluate the estimated model once at the measured joints (adaptive::EstimatedKinematics);
//   3. fuse: the hand's pose now, from the last measurement and the joints' motion since;
//   4. advance the phase machine (session_phase.hpp);
//   5. the reference for this phase (reference_generator.hpp): the joint trajectory, or the path
//      mapped into the camera frame, on the task's clock (task_clock.hpp), which slows to a stop
//      while the supervisor pauses for resistance and speeds up again when it resumes;
//   6. the supervisor's checks of the arm against its reference (tracking bound, encoders); the
//      control law (or the joint hold outside it), through the supervisor, to the driver;
//   7. the adaptation law, after the command has gone (a non-finite estimate is never applied: it
//      stops the exercise through the supervisor at the next tick);
//   8. publish the prediction as the tracker's prior; record; apply the new γ̂ for the next tick.
// One camera frame thus crosses each module once, in one direction: vision → mailbox → fusion →
// control law → driver; the prior goes back as a value through the mailbox's other direction.
// Real-time safe: noexcept, no allocation, no lock, no I/O.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>

#include "exoservo/adaptive/camera_fusion.hpp"
#include "exoservo/adaptive/estimated_kinematics.hpp"
#include "exoservo/adaptive/joint_observer.hpp"
#include "exoservo/control/controller.hpp"
#include "exoservo/control/reference_generator.hpp"
#include "exoservo/core/robot_driver.hpp"
#include "exoservo/control/session_phase.hpp"
#include "exoservo/control/supervisor.hpp"
#include "exoservo/control/task_clock.hpp"
#include "exoservo/control/therapy_task.hpp"
#include "exoservo/control/tick_record.hpp"
#include "exoservo/core/measurement_mailbox.hpp"

namespace exoservo::control {

struct SessionTickConfig {
  double dt = 0.0005;
  double settle_time = 1.0;                    ///< s at x0 before a Cartesian path starts
  double settle_after = 1.0;                   ///< joint tasks: s after the reference ends
  double pause_ramp_time = 0.3;                ///< s for the task's clock to stop or start again
  Vector7 hold_kp = Vector7::Constant(200.0);  ///< N·m/rad, joint hold while acquiring or lost
  Vector7 hold_kd = Vector7::Constant(20.0);   ///< N·m·s/rad
  adaptive::JointObserverConfig observer;      ///< the joints' velocity and acceleration
};

/// The most ticks a session of `task` runs: its reference and settling, and the pauses the
/// supervisor may make for resistance (they lengthen the session by as much).
std::int64_t session_max_ticks(const TherapyTask& task, const SessionTickConfig& config,
                               const SupervisorLimits& limits) noexcept;

class SessionTick {
 public:
  /// `model`: the loop's nominal model and calibration; the law must follow the task's space.
  /// Throws InputError otherwise.
  SessionTick(TherapyTask task, std::unique_ptr<Controller> controller, SafetySupervisor supervisor,
              adaptive::CameraFusion fusion, adaptive::EstimatedKinematics model, SessionTickConfig config);

  /// One tick at loop time t; every measurement taken from the mailbox is handed to `recorder`
  /// as it was received, and the tick's record is written to `record`.
  void operator()(double t, core::RobotDriver& driver, core::MeasurementMailbox& mailbox, Recorder& recorder,
                  TickRecord& record) noexcept;

  const TherapyTask& task() const noexcept { return task_; }
  const PhaseMachine& phases() const noexcept { return phases_; }
  const Controller& controller() const noexcept { return *controller_; }
  const SafetySupervisor& supervisor() const noexcept { return supervisor_; }
  const adaptive::CameraFusion& fusion() const noexcept { return fusion_; }
  const adaptive::EstimatedKinematics& model() const noexcept { return model_; }
  /// The reference has run its course (on the task's clock: pauses lengthen a session); never
  /// while the supervisor's stop sequence runs (it ends the session itself, once stopped).
  bool finished(double t) const noexcept;
  /// How much of the planned session (its reference and settling) has run at t, 0–1, on the
  /// task's clock: a pause holds it still rather than leaving the rest of the tick budget unused.
  double progress(double t) const noexcept;
  /// An operator's stop or a lost link, between ticks: the supervisor's stop sequence.
  void request_stop(double t, SafetyEventKind cause) noexcept { supervisor_.request_stop(t, cause); }

 private:
  void take_measurements(double t, core::MeasurementMailbox& mailbox, Recorder& recorder) noexcept;  // step 1
  void estimate_joint_motion(double t, core::RobotState& state) noexcept;                            // step 1
  ControlInput control_input(const core::RobotState& state, const Isometry3& T_hat) const noexcept;  // step 5
  void check_arm(double t, const ControlInput& in, const Isometry3& T_hat) noexcept;                // step 6
  Vector7 hold_torque(const core::RobotState& s) const noexcept;                                     // step 6
  bool tracking(double t) const noexcept;  // TickRecord::tracking
  void fill_record(const ControlInput& in, const Isometry3& T_hat, const Vector7& command, const Vector7& sent,
                   TickRecord& r) const noexcept;  // step 8

  TherapyTask task_;
  std::unique_ptr<Controller> controller_;
  SafetySupervisor supervisor_;
  adaptive::CameraFusion fusion_;
  adaptive::EstimatedKinematics model_;
  SessionTickConfig config_;
  std::optional<adaptive::JointObserver> observer_;  // none: the driver's velocity
  Vector7 dq_previous_ = Vector7::Zero();  // without an observer: the last tick's velocity
  Vector7 ddq_ = Vector7::Zero();          // the acceleration over the last tick
  Vector7 sent_previous_ = Vector7::Zero();  // what the supervisor sent last tick
  PhaseMachine phases_;
  TaskClock clock_;
  ReferenceGenerator reference_;
  bool adaptation_fault_ = false;  // a non-finite γ̂: the supervisor stops the exercise next tick
  double joint_end_ = 0.0;         // task time of the planned last tick (where a joint task ends)
};

}  // namespace exoservo::control
