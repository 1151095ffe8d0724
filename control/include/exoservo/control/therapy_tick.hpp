// The tick body shared by `sim` (virtual clock) and `run` (steady clock): read the driver, sample
// the reference, run the controller, pass the command through the safety supervisor, write the
// driver, record the tick. Real-time safe.
#pragma once

#include <memory>

#include "exoservo/control/controller.hpp"
#include "exoservo/control/robot_driver.hpp"
#include "exoservo/control/supervisor.hpp"
#include "exoservo/control/trajectory.hpp"
#include "exoservo/core/session_log.hpp"

namespace exoservo::control {

class JointTherapyTick {
 public:
  JointTherapyTick(JointTrajectory reference, std::unique_ptr<JointController> controller, SafetySupervisor supervisor,
                   double dt);

  /// One tick at loop time t (s). Fills every field of `sample` the loop knows (the simulator adds
  /// the true state and the torque that reached the joints).
  void operator()(double t, RobotDriver& driver, core::TickSample& sample) noexcept;

  const JointTrajectory& reference() const noexcept { return reference_; }
  const JointController& controller() const noexcept { return *controller_; }
  const SafetySupervisor& supervisor() const noexcept { return supervisor_; }

 private:
  JointTrajectory reference_;
  std::unique_ptr<JointController> controller_;
  SafetySupervisor supervisor_;
  double dt_;
};

}  // namespace exoservo::control
