// What the robot's own real-time controller does with a command (robotlink::RobotEndpoint decides
// which): pass the torque on; hold the posture where the hold began with a joint PD and the
// robot's nominal gravity model; or brake: the joints' mechanical brakes engaged (brake_engaged();
// they need no sensor, so a faulty encoder cannot mislead them), the motors holding the posture
// as a hold does until the brakes have had their engagement time, then no motor torque. Within
// the drives' ratings. Shared by `robot-server` and the fault matrix.
#pragma once

#include <limits>

#include "exoservo/core/types.hpp"
#include "exoservo/kinematics/forward_kinematics.hpp"
#include "exoservo/kinematics/robot_model.hpp"
#include "exoservo/robotlink/robot_endpoint.hpp"

namespace exoservo::robotsim {

class RobotFirmware {
 public:
  /// `brake_engage_s`: how long the brakes take to hold (sim::PlantConfig::brake_engage_s).
  RobotFirmware(kinematics::RobotModel model, const core::Vector7& q0, double brake_engage_s);
  /// The torque to apply this robot tick; real-time safe.
  core::Vector7 torque(const robotlink::RobotCommand& command, const core::RobotState& state) noexcept;
  /// True when the mode changed at the last call.
  bool mode_changed() const noexcept { return changed_; }
  robotlink::CommandMode mode() const noexcept { return mode_; }
  /// Whether the brakes are to be engaged (the plant's SimulatedExoskeleton::set_brake).
  bool brake_engaged() const noexcept { return mode_ == robotlink::CommandMode::kBrake; }

 private:
  kinematics::RobotModel model_;
  kinematics::Frames frames_;
  robotlink::CommandMode mode_ = robotlink::CommandMode::kBrake;
  core::Vector7 q_hold_;
  double brake_engage_s_;
  double mode_since_ = -std::numeric_limits<double>::infinity();  // robot time the mode began (powered up braked)
  core::Vector7 max_torque_;
  bool changed_ = false;
};

}  // namespace exoservo::robotsim
