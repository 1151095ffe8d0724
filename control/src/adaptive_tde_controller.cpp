#include "exoservo/control/adaptive_tde_controller.hpp"

#include <Eigen/Cholesky>

#include "exoservo/core/error.hpp"
#include "exoservo/kinematics/dynamics.hpp"
#include "exoservo/kinematics/jacobian.hpp"
#include "task_space_reference.hpp"

namespace exoservo::control {
namespace {

using task_space::JointReference;
using task_space::TaskErrors;
using task_space::TaskJacobian;
using task_space::joint_reference;
using task_space::task_errors;
using task_space::task_jacobian;

adaptive::AdaptationGains adaptation_gains(const AdaptiveTdeGains& g) { return {g.k_f, g.k1, g.k2, g.beta}; }

}  // namespace

AdaptiveTdeController::AdaptiveTdeController(const NominalModel& nominal, AdaptiveTdeConfig config)
    : config_(std::move(config)),
      armature_extra_(config_.gains.armature_fraction * config_.armature),
      filter_(config_.gains.lambda, config_.dt),
      adaptation_(adaptation_gains(config_.gains), nominal.gamma_start(), config_.gamma_lower,
                  config_.gamma_upper),
      tde_(config_.dt, config_.gains.tde_cutoff_hz),
      recursive_(config_.gains.k4, config_.gains.k4_forgetting_time, config_.dt) {
  const AdaptiveTdeGains& g = config_.gains;
  if (!(g.k1 > 0 && g.k2 > 0 && g.k3 >= 0 && g.beta > 0 && g.k4 >= 0 && g.null_space_gain >= 0)) {
    throw InputError("adaptive TDE: k1, k2, β must be positive, k3, k4 and k_n not negative");
  }
  const Vector5 gamma0 = nominal.gamma_start();
  if (!(gamma0.array() >= config_.gamma_lower.array()).all() ||
      !(gamma0.array() <= config_.gamma_upper.array()).all()) {
    throw InputError("adaptive TDE: the nominal kinematic parameters lie outside the adaptation bounds");
  }
}

void AdaptiveTdeController::reset(const ControlInput& in, const adaptive::EstimatedKinematics& model) noexcept {
  sample_.reset(model, in.T_cam_tool.translation());
  filter_.reset(sample_.W, sample_.x);
  tde_.reset();
  recursive_.reset();
  M0_previous_factor_.setIdentity();  // not read: Ĥ waits for one tick of history
  U_previous_.setZero();
  f_previous_.setZero();
}

AdaptiveDiagnostics AdaptiveTdeController::diagnostics() const noexcept {
  AdaptiveDiagnostics d;
  d.H_hat = tde_.H_hat();
  d.eps_hat = recursive_.eps_hat();
  d.prediction_error = adaptation_.prediction_error();
  d.manipulability = manipulability_;
  return d;
}

ControlStatus AdaptiveTdeController::update(const ControlInput& in, const adaptive::EstimatedKinematics& model,
                                            Vector7& tau) noexcept {
  return config_.task == CartesianTask::kPosition ? control_law<3>(in, model, tau) : control_law<6>(in, model, tau);
}

template <int M>
ControlStatus AdaptiveTdeController::control_law(const ControlInput& in, const adaptive::EstimatedKinematics& model,
                                                 Vector7& tau) noexcept {
  const AdaptiveTdeGains& g = config_.gains;
  const Vector7& dq = in.state.dq;
  const TaskJacobian<M> task = task_jacobian<M>(model, dq);
  const TaskErrors<M> err = task_errors<M>(in, task.J, g.beta);
  const JointReference ref = joint_reference<M>(task, err, in, config_.q_posture, g.null_space_gain, g.damping);
  manipulability_ = ref.manipulability;

  // Known dynamics on the estimated model: f = M̄⁻¹ (−C0 q̇ − G0) (3).
  core::Matrix7 M0 = model.mass_matrix();
  M0.diagonal() += armature_extra_;
  // C0 q̇ + G0 in one Newton–Euler pass (inverse dynamics at q̈ = 0): half the cost of the two
  // apart, and shared with the joint observer's drive (EstimatedKinematics::bias).
  const Vector7 bias = model.bias(dq);
  // Solved in place on a plain vector: Eigen then substitutes column by column instead of running
  // its blocked matrix kernels on an expression (a third of the solve's time).
  Vector7 f = -bias;
  const Eigen::LLT<core::Matrix7> M0_factor(M0);
  M0_factor.solveInPlace(f);

  // U as it reached the drives last tick: the torque the supervisor sent, through last tick's M̄,
  // solved with last tick's Cholesky factor (kept, not computed again: the steps LLT::solve takes).
  Vector7 U_applied = U_previous_;
  if (g.tde_on_sent_torque) {
    U_applied = in.tau_sent;
    M0_previous_factor_.triangularView<Eigen::Lower>().solveInPlace(U_applied);
    M0_previous_factor_.adjoint().triangularView<Eigen::Upper>().solveInPlace(U_applied);
  }
  const Vector7& H_hat = tde_.update(in.ddq, f_previous_, U_applied);  // (24)
  const Vector7 eps_hat = g.k4 > 0.0 ? recursive_.update(ref.s) : Vector7::Zero();  // (25)
  // (23), with k3 on ŝ_x in the task or on s in the joints (AdaptiveTdeGains::k3_joint_space).
  const Vector7 U =
      g.k3_joint_space
          ? Vector7(-task.J.transpose() * (g.k1 * err.e + g.k2 * err.e_dot) - g.k3 * ref.s + ref.eta_r_ddot - f - H_hat -
                    eps_hat)
          : Vector7(-task.J.transpose() * (g.k1 * err.e + g.k2 * err.e_dot + g.k3 * err.s_x) + ref.eta_r_ddot - f -
                    H_hat - eps_hat);
  tau = M0 * U;  // (27)
  M0_previous_factor_ = M0_factor.matrixLLT();
  U_previous_ = U;
  f_previous_ = f;
  return tau.allFinite() ? ControlStatus::kOk : ControlStatus::kNonFinite;
}

// γ̂ is driven by the camera's error, which does not depend on whether the command went out as
// computed: command_applied is not needed.
ControlStatus AdaptiveTdeController::adapt(const ControlInput& in, const adaptive::EstimatedKinematics& /*model*/,
                                           bool /*command_applied*/, Vector5& gamma) noexcept {
  // The filter (6–8) sees the camera's measurement and the joints at its capture, held between
  // frames (filtered_regressor.hpp says why).
  sample_.take(in);
  filter_.update(sample_.W, sample_.x);
  // The tracking term of (22) takes the camera's own error at capture, not the fused e_x: the
  // fused estimate carries the joints' motion since capture through γ̂, so ∂e_x/∂γ̂ ≈ Q·latency
  // and e_x fed back into γ̂ closes a loop on the estimate itself rather than on the arm. Either
  // way this term passes through the camera's 75–110 ms delay, which bounds k_f from below
  // (docs/results.md, "Seed 001 gains").
  // Q(q, q̇) of eq. (5) at the same capture as that error (not at the current joints, 75–110 ms
  // later: issue 14, item 4).
  adaptation_.update(filter_.phi(), filter_.z(), sample_.Q, sample_.error, in.dt);  // (22)
  if (!adaptation_.gamma_hat().allFinite()) {
    return ControlStatus::kNonFinite;  // the box projection lets NaN through: never into the model
  }
  gamma = adaptation_.gamma_hat();
  return ControlStatus::kOk;
}

template ControlStatus AdaptiveTdeController::control_law<3>(const ControlInput&, const adaptive::EstimatedKinematics&,
                                                             Vector7&) noexcept;
template ControlStatus AdaptiveTdeController::control_law<6>(const ControlInput&, const adaptive::EstimatedKinematics&,
                                                             Vector7&) noexcept;

}  // namespace exoservo::control
