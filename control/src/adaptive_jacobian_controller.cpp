#include "exoservo/control/adaptive_jacobian_controller.hpp"

#include "exoservo/core/error.hpp"
#include "exoservo/kinematics/regressor.hpp"
#include "task_space_reference.hpp"

namespace exoservo::control {

AdaptiveJacobianController::AdaptiveJacobianController(const NominalModel& nominal, AdaptiveJacobianConfig config)
    : config_(std::move(config)), gamma0_(nominal.gamma_start()), gamma_hat_(gamma0_) {
  const AdaptiveJacobianGains& g = config_.gains;
  if (!(g.kp > 0 && g.kv >= 0 && g.alpha > 0 && g.ks > 0 && g.null_space_gain >= 0 &&
        (g.kinematic_rate.array() >= 0).all() && g.mass_rate >= 0 && g.first_moment_rate >= 0 &&
        g.inertia_rate >= 0 && g.rotor_rate >= 0)) {
    throw InputError("adaptive Jacobian: kp, α and ks must be positive, kv, k_n and the adaptation rates not negative");
  }
  if (!(gamma0_.array() >= config_.gamma_lower.array()).all() ||
      !(gamma0_.array() <= config_.gamma_upper.array()).all()) {
    throw InputError("adaptive Jacobian: the nominal kinematic parameters lie outside the adaptation bounds");
  }
  theta_d0_ = kinematics::dynamic_parameters(nominal.model);
  for (int i = 0; i < core::kDof; ++i) {
    const int at = kinematics::kLinkParameters * i;
    theta_d0_[at + kinematics::kLinkParameters - 1] = config_.armature[i];
    rate_d_[at] = g.mass_rate;
    rate_d_.segment<3>(at + 1).setConstant(g.first_moment_rate);
    rate_d_.segment<6>(at + 4).setConstant(g.inertia_rate);
    rate_d_[at + 10] = g.rotor_rate;
  }
  theta_d_ = theta_d0_;
  Y_d_.setZero();
}

void AdaptiveJacobianController::reset(const ControlInput& in, const adaptive::EstimatedKinematics& model) noexcept {
  sample_.reset(model, in.T_cam_tool.translation());
  // θ̂ carries over from a session's earlier law phase; a new controller starts at the nominal.
}

AdaptiveDiagnostics AdaptiveJacobianController::diagnostics() const noexcept {
  AdaptiveDiagnostics d;
  d.manipulability = manipulability_;
  return d;
}

ControlStatus AdaptiveJacobianController::update(const ControlInput& in, const adaptive::EstimatedKinematics& model,
                                                 Vector7& tau) noexcept {
  return config_.task == CartesianTask::kPosition ? control_law<3>(in, model, tau) : control_law<6>(in, model, tau);
}

template <int M>
ControlStatus AdaptiveJacobianController::control_law(const ControlInput& in,
                                                      const adaptive::EstimatedKinematics& model,
                                                      Vector7& tau) noexcept {
  const AdaptiveJacobianGains& g = config_.gains;
  const Vector7& dq = in.state.dq;
  const task_space::TaskJacobian<M> task = task_space::task_jacobian<M>(model, dq);
  const task_space::TaskErrors<M> err = task_space::task_errors<M>(in, task.J, g.alpha);
  const task_space::JointReference ref =
      task_space::joint_reference<M>(task, err, in, config_.q_posture, g.null_space_gain, g.damping);
  manipulability_ = ref.manipulability;
  kinematics::dynamic_regressor(model.frames(), model.model().gravity, dq, ref.eta_r_dot, ref.eta_r_ddot, Y_d_);
  tau = -task.J.transpose() * (g.kv * err.e_dot + g.kp * err.e) - g.ks * ref.s + Y_d_ * theta_d_;
  s_ = ref.s;  // for adapt(), with Y_d_
  return tau.allFinite() ? ControlStatus::kOk : ControlStatus::kNonFinite;
}

ControlStatus AdaptiveJacobianController::adapt(const ControlInput& in, const adaptive::EstimatedKinematics& /*model*/,
                                                bool command_applied, Vector5& gamma) noexcept {
  // θ̂̇_d = −L_d Y_dᵀ s, with this tick's Y_d and s, after τ took the old estimate (explicit
  // Euler); only on a tick whose command reached the motors as computed: the Lyapunov argument
  // holds for the torque applied, and a clipped command would teach θ̂_d the limiter.
  if (command_applied) {
    theta_d_ -= in.dt * rate_d_.cwiseProduct(Y_d_.transpose() * s_);
    ++dynamic_updates_;
  }
  if (!theta_d_.allFinite()) {
    return ControlStatus::kNonFinite;
  }
  sample_.take(in);
  // Y_k = Q of eq. (5) at the camera sample's capture, with the camera's error of the same
  // instant: the pairing the Lyapunov argument needs (not the current joints, 75–110 ms later).
  const kinematics::Matrix35& Y_k = sample_.Q;
  const double k = config_.gains.kp + config_.gains.alpha * config_.gains.kv;
  gamma_hat_ += in.dt * config_.gains.kinematic_rate.cwiseProduct(Y_k.transpose() * (k * sample_.error));
  gamma_hat_ = gamma_hat_.cwiseMax(config_.gamma_lower).cwiseMin(config_.gamma_upper);
  if (!gamma_hat_.allFinite()) {
    return ControlStatus::kNonFinite;
  }
  gamma = gamma_hat_;
  return ControlStatus::kOk;
}

template ControlStatus AdaptiveJacobianController::control_law<3>(const ControlInput&,
                                                                  const adaptive::EstimatedKinematics&,
                                                                  Vector7&) noexcept;
template ControlStatus AdaptiveJacobianController::control_law<6>(const ControlInput&,
                                                                  const adaptive::EstimatedKinematics&,
                                                                  Vector7&) noexcept;

}  // namespace exoservo::control
