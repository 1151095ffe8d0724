#include "exoservo/robotsim/robot_firmware.hpp"

#include "exoservo/kinematics/dynamics.hpp"

namespace exoservo::robotsim {
namespace {
constexpr double kHoldKp = 200.0, kHoldKd = 20.0;  // N·m/rad, N·m·s/rad: as the loop's own joint hold
}  // namespace

RobotFirmware::RobotFirmware(kinematics::RobotModel model, const core::Vector7& q0, double brake_engage_s)
    : model_(std::move(model)), q_hold_(q0), brake_engage_s_(brake_engage_s) {
  for (int j = 0; j < core::kDof; ++j) {
    max_torque_[j] = model_.joints[static_cast<std::size_t>(j)].limits.max_torque;
  }
}

core::Vector7 RobotFirmware::torque(const robotlink::RobotCommand& command, const core::RobotState& state) noexcept {
  changed_ = command.mode != mode_;
  if (changed_) {
    mode_ = command.mode;
    q_hold_ = state.q;
    mode_since_ = state.t;
  }
  core::Vector7 tau = command.tau;
  const bool braked = mode_ == robotlink::CommandMode::kBrake && state.t - mode_since_ >= brake_engage_s_;
  if (braked) {
    tau.setZero();  // the brakes hold the arm
  } else if (mode_ != robotlink::CommandMode::kTorque) {
    // A hold, or a brake still engaging: the motors carry the arm meanwhile.
    kinematics::forward_kinematics(model_, state.q, frames_);
    tau = kinematics::gravity_torque(model_, frames_) + kHoldKp * (q_hold_ - state.q) - kHoldKd * state.dq;
  }
  // A drive never applies more than its rating, whatever it is sent.
  return tau.cwiseMax(-max_torque_).cwiseMin(max_torque_);
}

}  // namespace exoservo::robotsim
