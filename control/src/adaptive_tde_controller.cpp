#include "exoservo/control/adaptive_tde_controller.hpp"

#include <Eigen/Cholesky>

#include "exoservo/core/error.hpp"
#include "exoservo/kinematics/dynamics.hpp"
#include "exoservo/kinematics/jacobian.hpp"

namespace exoservo::control {
namespace {

constexpr double kOrientationLength = 0.1;  // m: about a hand's length

adaptive::AdaptationGains adaptation_gains(const AdaptiveTdeGains& g) { return {g.k_f, g.k1, g.k2, g.beta}; }

template <int M>
using VectorM = Eigen::Matrix<double, M, 1>;
template <int M>
using MatrixM7 = Eigen::Matrix<double, M, core::kDof>;
template <int M>
using Matrix7M = Eigen::Matrix<double, core::kDof, M>;

/// Ĵ and its derivative in the camera frame, the task's M rows. The pose task's orientation rows
/// are in metres: the displacement of a point kOrientationLength from the hand for a small
/// rotation. With rotations in radians, the same k1, k2, k3 and β would make the orientation loop
/// (1/L)² ≈ 100 times stiffer than the position loop, which the delayed loop cannot carry.
template <int M>
struct TaskJacobian {
  MatrixM7<M> J;
  MatrixM7<M> J_dot;
};

template <int M>
TaskJacobian<M> task_jacobian(const adaptive::EstimatedKinematics& model, const Vector7& dq) noexcept {
  const Matrix3 R = model.T_cam_base().linear();
  const core::Matrix67 J_base = kinematics::tool_jacobian(model.frames());
  const core::Matrix67 J_dot_base = kinematics::tool_jacobian_derivative(model.frames(), dq);
  core::Matrix67 J_cam;
  core::Matrix67 J_dot_cam;
  J_cam << R * J_base.topRows<3>(), R * J_base.bottomRows<3>();
  J_dot_cam << R * J_dot_base.topRows<3>(), R * J_dot_base.bottomRows<3>();
  TaskJacobian<M> out{J_cam.topRows<M>(), J_dot_cam.topRows<M>()};
  if constexpr (M == 6) {
    out.J.template bottomRows<3>() *= kOrientationLength;
    out.J_dot.template bottomRows<3>() *= kOrientationLength;
  }
  return out;
}

/// Errors (9), the required task velocity and acceleration (10, 11), the sliding vector (13).
template <int M>
struct TaskErrors {
  VectorM<M> e;       // e_x = x̂ − x_d
  VectorM<M> e_dot;   // ė̂_x = Ĵ q̇ − ẋ_d (12)
  VectorM<M> xr_dot;  // ẋ_r (10)
  VectorM<M> xr_ddot; // ẍ_r (11)
  VectorM<M> s_x;     // ŝ_x (13, 21)
};

template <int M>
TaskErrors<M> task_errors(const ControlInput& in, const MatrixM7<M>& J, double beta) noexcept {
  const CartesianReference& ref = in.cartesian_reference;
  VectorM<M> xd_dot;
  VectorM<M> xd_ddot;
  TaskErrors<M> t;
  t.e.template head<3>() = in.T_cam_tool.translation() - ref.x;
  xd_dot.template head<3>() = ref.dx;
  xd_ddot.template head<3>() = ref.ddx;
  if constexpr (M == 6) {
    const Eigen::AngleAxisd error(in.T_cam_tool.linear() * ref.R.transpose());
    t.e.template tail<3>() = kOrientationLength * error.angle() * error.axis();
    xd_dot.template tail<3>().setZero();  // the orientation is held
    xd_ddot.template tail<3>().setZero();
  }
  t.e_dot = J * in.state.dq - xd_dot;
  t.xr_dot = xd_dot - beta * t.e;
  t.xr_ddot = xd_ddot - beta * t.e_dot;
  t.s_x = t.e_dot + beta * t.e;
  return t;
}

/// The joint-space reference velocity and acceleration (15, 16) with the null-space posture pull,
/// and the joint sliding vector s (17).
struct JointReference {
  Vector7 eta_r_dot;
  Vector7 eta_r_ddot;
  Vector7 s;
  double manipulability = 0.0;
};

template <int M>
JointReference joint_reference(const TaskJacobian<M>& task, const TaskErrors<M>& err, const ControlInput& in,
                               const Vector7& q_posture, double null_space_gain,
                               const kinematics::DampingPolicy& damping) noexcept {
  using MatrixM = Eigen::Matrix<double, M, M>;
  const MatrixM7<M>& J = task.J;
  const MatrixM7<M>& J_dot = task.J_dot;
  const Vector7& q = in.state.q;
  const Vector7& dq = in.state.dq;
  // Ĵ⁺ (15) and its time derivative for (16): d/dt [Jᵀ A⁻¹] = J̇ᵀ A⁻¹ − J⁺ Ȧ A⁻¹, A = J Jᵀ + λ² I.
  kinematics::PseudoInverse<M> pinv;
  kinematics::damped_pseudo_inverse<M>(J, damping, pinv);
  const Matrix7M<M>& J_pinv = pinv.J_pinv;
  const MatrixM& A_inv = pinv.A_inv;
  // Ȧ with λ held: the full derivative adds 2λλ̇·I, which is zero away from singularities (λ = 0)
  // and left out inside the damped region, where λ follows the manipulability w and J̇⁺ is then
  // approximate (seed 001 eq. 16 has no damping; the damping is Nakamura & Hanafusa's).
  const MatrixM A_dot = J_dot * J.transpose() + J * J_dot.transpose();
  const Matrix7M<M> J_pinv_dot = J_dot.transpose() * A_inv - J_pinv * A_dot * A_inv;
  // Null space: pull the redundant degrees toward the posture.
  const core::Matrix7 N = core::Matrix7::Identity() - J_pinv * J;
  const core::Matrix7 N_dot = -(J_pinv_dot * J + J_pinv * J_dot);
  const Vector7 nu = null_space_gain * (q_posture - q);
  const Vector7 nu_dot = -null_space_gain * dq;
  JointReference r;
  r.eta_r_dot = J_pinv * err.xr_dot + N * nu;                                               // (15)
  r.eta_r_ddot = J_pinv * err.xr_ddot + J_pinv_dot * err.xr_dot + N_dot * nu + N * nu_dot;  // (16)
  r.s = dq - r.eta_r_dot;                                                                   // (17)
  r.manipulability = pinv.manipulability;
  return r;
}

}  // namespace

AdaptiveTdeController::AdaptiveTdeController(const NominalModel& nominal, AdaptiveTdeConfig config)
    : config_(std::move(config)),
      armature_extra_(config_.gains.armature_fraction * config_.armature),
      filter_(config_.gains.lambda, config_.dt),
      adaptation_(adaptation_gains(config_.gains), kinematics::kinematic_parameters(nominal.model), config_.gamma_lower,
                  config_.gamma_upper),
      tde_(config_.dt, config_.gains.tde_cutoff_hz),
      recursive_(config_.gains.k4, config_.gains.k4_forgetting_time, config_.dt) {
  const AdaptiveTdeGains& g = config_.gains;
  if (!(g.k1 > 0 && g.k2 > 0 && g.k3 >= 0 && g.beta > 0 && g.k4 >= 0 && g.null_space_gain >= 0)) {
    throw InputError("adaptive TDE: k1, k2, β must be positive, k3, k4 and k_n not negative");
  }
  const Vector5 gamma0 = kinematics::kinematic_parameters(nominal.model);
  if (!(gamma0.array() >= config_.gamma_lower.array()).all() ||
      !(gamma0.array() <= config_.gamma_upper.array()).all()) {
    throw InputError("adaptive TDE: the nominal kinematic parameters lie outside the adaptation bounds");
  }
}

void AdaptiveTdeController::reset(const ControlInput& in, const adaptive::EstimatedKinematics& model) noexcept {
  sample_W_ = model.T_cam_base().linear() * kinematics::position_regressor(model.frames());
  sample_x_ = in.T_cam_tool.translation();
  sample_error_.setZero();
  sample_t_capture_ = -1.0;
  filter_.reset(sample_W_, sample_x_);
  tde_.reset();
  recursive_.reset();
  M0_previous_.setIdentity();  // not read: Ĥ waits for one tick of history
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
  core::Matrix7 M0 = kinematics::mass_matrix(model.model(), model.frames());
  M0.diagonal() += armature_extra_;
  // C0 q̇ + G0 in one Newton–Euler pass (inverse dynamics at q̈ = 0): half the cost of the two apart.
  const Vector7 bias = kinematics::inverse_dynamics(model.model(), model.frames(), dq, Vector7::Zero());
  // Solved in place on a plain vector: Eigen then substitutes column by column instead of running
  // its blocked matrix kernels on an expression (a third of the solve's time).
  Vector7 f = -bias;
  Eigen::LLT<core::Matrix7>(M0).solveInPlace(f);

  // U as it reached the drives last tick: the torque the supervisor sent, through last tick's M̄.
  const Vector7 U_applied =
      g.tde_on_sent_torque ? Vector7(Eigen::LLT<core::Matrix7>(M0_previous_).solve(in.tau_sent)) : U_previous_;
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
  M0_previous_ = M0;
  U_previous_ = U;
  f_previous_ = f;
  return tau.allFinite() ? ControlStatus::kOk : ControlStatus::kNonFinite;
}

ControlStatus AdaptiveTdeController::adapt(const ControlInput& in, const adaptive::EstimatedKinematics& model,
                                           Vector5& gamma) noexcept {
  // The filter (6–8) sees the camera's measurement and the joints at its capture, held between
  // frames (filtered_regressor.hpp says why).
  if (in.camera.anchor != nullptr && in.camera.anchor->t_capture != sample_t_capture_) {
    sample_t_capture_ = in.camera.anchor->t_capture;
    sample_W_ = in.camera.anchor->kinematics.W;
    sample_x_ = in.camera.anchor->T_cam_tool.translation();
    sample_error_ = sample_x_ - in.camera.x_reference;
  }
  filter_.update(sample_W_, sample_x_);
  // Q(q, q̇) of eq. (5) at the current joints, camera frame.
  const kinematics::Matrix35 Q = model.T_cam_base().linear() * kinematics::velocity_regressor(model.frames(), in.state.dq);
  // The tracking term of (22) takes the camera's own error at capture, not the fused e_x: the
  // fused estimate carries the joints' motion since capture through γ̂, so ∂e_x/∂γ̂ ≈ Q·latency
  // and e_x fed back into γ̂ closes a loop on the estimate itself rather than on the arm. Either
  // way this term passes through the camera's 75–110 ms delay, which bounds k_f from below
  // (docs/results.md, "Seed 001 gains").
  adaptation_.update(filter_.phi(), filter_.z(), Q, sample_error_, in.dt);  // (22)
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
