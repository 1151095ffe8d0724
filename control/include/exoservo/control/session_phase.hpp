// The phases of a session, and when one gives way to the next.
//   Acquiring (Cartesian tasks only): until the camera has seen the hand, the joints hold the rest
//     posture (PD plus gravity) and nothing moves.
//   Settling (Cartesian): from the first fused estimate x0 the law holds x_d = x0 for settle_time.
//   Exercising: the reference runs. Joint tasks start here, at t = 0.
//   Holding (Cartesian): the camera was lost for longer than the fusion tolerates; the joints hold
//     their posture of that moment for 2 s, then the session ends (a therapist restarts the
//     exercise), reported as an event.
#pragma once

#include "exoservo/adaptive/camera_fusion.hpp"
#include "exoservo/control/controller.hpp"
#include "exoservo/control/session_states.hpp"

namespace exoservo::control {


class PhaseMachine {
 public:
  PhaseMachine(TaskSpace space, double settle_time, double duration) noexcept;

  /// What changed at this tick: the law takes over the arm (a joint task's first tick; a
  /// Cartesian task's first fused estimate), the path starts, the camera is lost.
  enum class Change { kNone, kLawTakesOver, kPathStarts, kCameraLost };
  /// Moves on given the fusion's state at loop time t. Real-time safe.
  Change advance(double t, adaptive::FusionState fusion) noexcept;

  SessionPhase phase() const noexcept { return phase_; }
  /// The law (not the joint hold) drives the arm.
  bool law_active() const noexcept { return phase_ == SessionPhase::kSettling || phase_ == SessionPhase::kExercising; }
  /// When the reference started (−1 before).
  double exercise_start() const noexcept { return t0_; }
  /// A Cartesian task whose path has run (`path_time`: s of it, on the task's clock, which pauses
  /// stop) and whose hand has settled for settle_time, or that has held its posture for kHoldTime
  /// since the camera was lost. Joint tasks end by their reference's length (SessionTick).
  bool finished(double t, double path_time) const noexcept;
  static constexpr double kHoldTime = 2.0;  ///< s

 private:
  TaskSpace space_;
  double settle_time_;
  double duration_;
  SessionPhase phase_;
  double t_settle_ = -1.0;
  double t0_ = -1.0;
  double t_lost_ = -1.0;
  bool started_ = false;
};

}  // namespace exoservo::control
