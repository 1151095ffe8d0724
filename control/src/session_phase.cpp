#include "exoservo/control/session_phase.hpp"

namespace exoservo::control {

const char* to_string(SessionPhase phase) noexcept {
  switch (phase) {
    case SessionPhase::kAcquiring:
      return "acquiring";
    case SessionPhase::kSettling:
      return "settling";
    case SessionPhase::kExercising:
      return "exercising";
    case SessionPhase::kHolding:
      return "holding (camera lost)";
  }
  return "unknown";
}

PhaseMachine::PhaseMachine(TaskSpace space, double settle_time, double duration) noexcept
    : space_(space),
      settle_time_(settle_time),
      duration_(duration),
      phase_(space == TaskSpace::kJoint ? SessionPhase::kExercising : SessionPhase::kAcquiring),
      t0_(space == TaskSpace::kJoint ? 0.0 : -1.0) {}

PhaseMachine::Change PhaseMachine::advance(double t, adaptive::FusionState fusion) noexcept {
  if (space_ == TaskSpace::kJoint) {
    // The reference runs from t = 0; the camera, if any, only observes.
    const bool first = !started_;
    started_ = true;
    return first ? Change::kLawTakesOver : Change::kNone;
  }
  Change change = Change::kNone;
  if (phase_ == SessionPhase::kAcquiring && fusion == adaptive::FusionState::kTracking) {
    phase_ = SessionPhase::kSettling;
    t_settle_ = t;
    change = Change::kLawTakesOver;
  }
  if (phase_ == SessionPhase::kSettling && t - t_settle_ >= settle_time_) {
    phase_ = SessionPhase::kExercising;
    t0_ = t;
    change = change == Change::kNone ? Change::kPathStarts : change;
  }
  if (law_active() && fusion == adaptive::FusionState::kLost) {
    phase_ = SessionPhase::kHolding;
    t_lost_ = t;
    change = Change::kCameraLost;
  }
  return change;
}

bool PhaseMachine::finished(double t, double path_time) const noexcept {
  if (space_ == TaskSpace::kJoint) {
    return false;
  }
  return (phase_ == SessionPhase::kExercising && path_time > duration_ + settle_time_) ||
         (phase_ == SessionPhase::kHolding && t - t_lost_ > kHoldTime);
}

}  // namespace exoservo::control
