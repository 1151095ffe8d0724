// The states a session's records carry, in a header of their own so that naming one costs no
// other include: the session's phase (session_phase.hpp moves it on), the supervisor's state and
// its events (supervisor.hpp raises them).
#pragma once

namespace exoservo::control {

/// Acquiring (Cartesian only: until the camera has seen the hand), settling, exercising, holding
/// (a lost camera). log.csv codes 0–3.
enum class SessionPhase { kAcquiring, kSettling, kExercising, kHolding };
const char* to_string(SessionPhase phase) noexcept;

/// kBraking: the stop for a sensor that cannot be trusted (a hold would act on its reading): the
/// torque ramps to zero at the rate limit with the robot's brakes engaged, for hold_time.
enum class SafetyState { kRunning, kHolding, kStopped, kBraking };  // log.csv codes 0–3
const char* to_string(SafetyState state) noexcept;

enum class SafetyEventKind {
  kWorkspace,
  kVelocity,
  kTorqueLimit,
  kNonFinite,
  kControllerFault,
  kTrackingError,  ///< the arm is too far from its reference
  kOperatorStop,   ///< the operator asked the session to stop (SIGINT, SIGTERM)
  kCommunication,  ///< the robot's state stopped arriving
  kSensorFault,    ///< a joint's reading does not change while its reference moves (stuck or blocked): brake
  kActuatorFault,  ///< a drive does not apply the torque it is sent: brake
  kResistancePause,  ///< sustained resistance: the exercise pauses (the session goes on)
  kResumed,          ///< the resistance subsided: the exercise resumes (value: the pause, s)
  kResistanceStop,   ///< the resistance outlasted the session's pause budget: stop
};
const char* to_string(SafetyEventKind kind) noexcept;

/// False for the events after which the session goes on (a pause, a resume).
bool stops_session(SafetyEventKind kind) noexcept;

}  // namespace exoservo::control
