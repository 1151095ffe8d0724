// The reference a session's law follows in its phase, on the task's clock (task_clock.hpp): a
// joint task's trajectory (seed 000); a Cartesian task's hand path mapped into the camera frame
// through the calibration, x_d = x0 + R_cam_base · offset(τ − τ0) (seed 001: offsets in the base
// frame, the patient's, from where the law took the hand over), or x0 still before the path and
// after it; and x_d at the capture of the camera's last measurement (the camera's own error, which
// eq. (22) adapts on and which, unlike the fused one, does not move when γ̂ does). It holds x0 and
// R0, the task clock's lag when the path started, and the posture a lost camera holds.
// A value type; real-time safe.
#pragma once

#include "exoservo/control/controller.hpp"
#include "exoservo/control/session_phase.hpp"
#include "exoservo/control/task_clock.hpp"
#include "exoservo/control/therapy_task.hpp"

namespace exoservo::control {

class ReferenceGenerator {
 public:
  explicit ReferenceGenerator(const Vector7& rest) noexcept : q_hold_(rest) {}

  /// What this tick's change of phase does to the reference: the law takes the hand over where
  /// the fused estimate T_hat puts it; the path starts at the clock's lag now; a lost camera
  /// holds the joints at q.
  void on_change(PhaseMachine::Change change, SessionPhase phase, const Isometry3& T_hat, const Vector7& q,
                 double lag) noexcept;

  /// The references of `in` (whose state and camera anchor are set) for this tick.
  void fill(ControlInput& in, const TherapyTask& task, const PhaseMachine& phases, const TaskClock& clock,
            const Matrix3& R_cam_base) const noexcept;

  /// Where the path's own time starts on the task's clock (Cartesian tasks; 0 for a joint task,
  /// whose reference starts at t = 0).
  double path_t0(const TherapyTask& task, const PhaseMachine& phases) const noexcept {
    return task.is_cartesian() ? phases.exercise_start() - path_start_lag_ : 0.0;
  }
  /// The posture the joints hold outside the law (the rest, or where the camera was lost).
  const Vector7& q_hold() const noexcept { return q_hold_; }

 private:
  Vector3 x0_ = Vector3::Zero();  // Cartesian: where the hand was when the law took over (camera frame)
  Matrix3 R0_ = Matrix3::Identity();
  Vector7 q_hold_;
  double path_start_lag_ = 0.0;  // the clock's lag when the Cartesian path started
};

}  // namespace exoservo::control
