// What the loop talks to: a real robot's driver or the simulated plant. The loop reads the state,
// computes, writes a torque; it never knows which it has.
#pragma once

#include "exoservo/core/types.hpp"

namespace exoservo::control {

class RobotDriver {
 public:
  virtual ~RobotDriver() = default;
  /// The latest measured state (encoder positions, velocity estimate, time). Real-time safe.
  virtual core::RobotState read() noexcept = 0;
  /// The joint torque command for this tick, N·m. Real-time safe.
  virtual void write(const core::Vector7& tau) noexcept = 0;
};

}  // namespace exoservo::control
