#include "exoservo/control/joint_controllers.hpp"

#include "exoservo/kinematics/dynamics.hpp"

namespace exoservo::control {

Vector7 coulomb_friction(const NominalModel& nominal, const Vector7& dq) noexcept {
  return nominal.coulomb.cwiseProduct((dq / nominal.coulomb_smoothing).array().tanh().matrix());
}

PidController::PidController(const PidGains& gains) : gains_(gains) {}

ControlStatus PidController::update(const ControlInput& in, const adaptive::EstimatedKinematics& /*model*/,
                                    Vector7& tau) noexcept {
  const Vector7 E = in.joint_reference.q - in.state.q;  // eq. (6)
  const Vector7 E_dot = in.joint_reference.dq - in.state.dq;
  integral_ += E * in.dt;
  tau = gains_.kp.cwiseProduct(E) + gains_.ki.cwiseProduct(integral_) + gains_.kd.cwiseProduct(E_dot);
  return tau.allFinite() ? ControlStatus::kOk : ControlStatus::kNonFinite;
}

ComputedTorqueController::ComputedTorqueController(const CtcGains& gains, NominalModel nominal)
    : gains_(gains), nominal_(std::move(nominal)) {}

ControlStatus ComputedTorqueController::update(const ControlInput& in, const adaptive::EstimatedKinematics& model,
                                               Vector7& tau) noexcept {
  const Vector7 E = in.joint_reference.q - in.state.q;  // eq. (6): E = θ_d − θ
  const Vector7 E_dot = in.joint_reference.dq - in.state.dq;
  integral_ += E * in.dt;
  // eq. (4)
  const Vector7 v =
      in.joint_reference.ddq + gains_.kv.cwiseProduct(E_dot) + gains_.kp.cwiseProduct(E) + gains_.ki.cwiseProduct(integral_);
  const kinematics::RobotModel& m = model.model();
  const kinematics::Frames& frames = model.frames();
  tau = kinematics::mass_matrix(m, frames) * v + kinematics::coriolis_torque(m, frames, in.state.dq) +
        kinematics::gravity_torque(m, frames) + coulomb_friction(nominal_, in.state.dq);
  return tau.allFinite() ? ControlStatus::kOk : ControlStatus::kNonFinite;
}

SlidingModeController::SlidingModeController(const SmcGains& gains, NominalModel nominal)
    : gains_(gains), nominal_(std::move(nominal)) {}

ControlStatus SlidingModeController::update(const ControlInput& in, const adaptive::EstimatedKinematics& model,
                                            Vector7& tau) noexcept {
  const Vector7 e = in.state.q - in.joint_reference.q;  // eq. (8): e = θ − θ_d (opposite to eq. 6)
  const Vector7 e_dot = in.state.dq - in.joint_reference.dq;
  sigma_ = gains_.lambda.cwiseProduct(e) + e_dot;                                     // eq. (10)
  const Vector7 sat = sigma_.cwiseQuotient(gains_.phi).cwiseMax(-1.0).cwiseMin(1.0);  // eq. (15)
  // eq. (21)
  const Vector7 a = gains_.lambda.cwiseProduct(e_dot) - in.joint_reference.ddq + gains_.k.cwiseProduct(sat);
  const kinematics::RobotModel& m = model.model();
  const kinematics::Frames& frames = model.frames();
  tau = -kinematics::mass_matrix(m, frames) * a + kinematics::coriolis_torque(m, frames, in.state.dq) +
        kinematics::gravity_torque(m, frames) + coulomb_friction(nominal_, in.state.dq);
  return tau.allFinite() ? ControlStatus::kOk : ControlStatus::kNonFinite;
}

}  // namespace exoservo::control
