#include "exoservo/control/therapy_tick.hpp"

#include "exoservo/core/error.hpp"

namespace exoservo::control {

JointTherapyTick::JointTherapyTick(JointTrajectory reference, std::unique_ptr<JointController> controller,
                                   SafetySupervisor supervisor, double dt)
    : reference_(std::move(reference)),
      controller_(std::move(controller)),
      supervisor_(std::move(supervisor)),
      dt_(dt) {
  if (!controller_) {
    throw InputError("therapy tick: no controller");
  }
  controller_->reset();
}

void JointTherapyTick::operator()(double t, RobotDriver& driver, core::TickSample& sample) noexcept {
  ControlInput input;
  input.state = driver.read();
  input.state.t = t;
  input.reference = reference_.sample(t);
  input.dt = dt_;
  Vector7 command = Vector7::Zero();
  const ControlStatus status = controller_->update(input, command);
  const Vector7 sent = supervisor_.filter(input.state, command, status == ControlStatus::kOk);
  driver.write(sent);

  sample.t = t;
  sample.q_ref = input.reference.q;
  sample.dq_ref = input.reference.dq;
  sample.q = input.state.q;
  sample.dq = input.state.dq;
  sample.q_true = input.state.q;
  sample.dq_true = input.state.dq;
  sample.tau_command = command;
  sample.tau_sent = sent;
  sample.tau_joint = sent;
  sample.safety_state = static_cast<int>(supervisor_.state());
}

}  // namespace exoservo::control
