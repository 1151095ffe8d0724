// What the loop talks to: a real robot's driver or the simulated plant. The loop reads the state,
// computes, writes a torque; it never knows which it has.
#pragma once

#include "exoservo/core/types.hpp"

namespace exoservo::core {

class RobotDriver {
 public:
  virtual ~RobotDriver() = default;
  /// The latest measured state (encoder positions, velocity estimate, time). Real-time safe.
  virtual RobotState read() noexcept = 0;
  /// The joint torque command for this tick, N·m. Real-time safe.
  virtual void write(const Vector7& tau) noexcept = 0;
  /// False once the driver has lost the robot (no new state within its timeout): the tick then
  /// stops the exercise (SafetyEventKind::kCommunication). Real-time safe.
  virtual bool link_ok() const noexcept { return true; }
  /// Engages the robot's brakes (the supervisor's answer to a sensor it cannot trust: a hold would
  /// act on the faulty reading). Sticky for the rest of the session; the torque written after it
  /// still ramps to zero, and a robot whose brake holds the joints may ignore it. Real-time safe.
  virtual void engage_brakes() noexcept {}
};

}  // namespace exoservo::core
