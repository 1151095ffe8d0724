#include "robot_firmware.hpp"

#include "exoservo/kinematics/dynamics.hpp"

namespace exoservo::apps {
namespace {
constexpr double kHoldKp = 200.0, kHoldKd = 20.0;    // N·m/rad, N·m·s/rad: as the loop's own joint hold
constexpr double kBrakeKp = 1000.0, kBrakeKd = 40.0;
}  // namespace

RobotFirmware::RobotFirmware(kinematics::RobotModel model, const core::Vector7& q0)
    : model_(std::move(model)), q_hold_(q0) {}

core::Vector7 RobotFirmware::torque(const robotlink::RobotCommand& command, const core::RobotState& state) noexcept {
  changed_ = command.mode != mode_;
  if (changed_) {
    mode_ = command.mode;
    q_hold_ = state.q;
  }
  if (mode_ == robotlink::CommandMode::kTorque) {
    return command.tau;
  }
  const bool brake = mode_ == robotlink::CommandMode::kBrake;
  kinematics::forward_kinematics(model_, state.q, frames_);
  return kinematics::gravity_torque(model_, frames_) + (brake ? kBrakeKp : kHoldKp) * (q_hold_ - state.q) -
         (brake ? kBrakeKd : kHoldKd) * state.dq;
}

}  // namespace exoservo::apps
