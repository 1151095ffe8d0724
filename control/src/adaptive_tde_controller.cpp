#include "exoservo/control/adaptive_tde_controller.hpp"

#include <Eigen/Cholesky>

#include "exoservo/core/error.hpp"
#include "exoservo/kinematics/dynamics.hpp"
#include "exoservo/kinematics/jacobian.hpp"
#include "exoservo/kinematics/regressor.hpp"

namespace exoservo::control {
namespace {

constexpr double kOrientationLength = 0.1;  // m: about a hand's length

adaptive::AdaptationGains adaptation_gains(const AdaptiveTdeGains& g) { return {g.k_f, g.k1, g.k2, g.beta}; }

}  // namespace

AdaptiveTdeController::AdaptiveTdeController(const NominalModel& nominal, AdaptiveTdeConfig config)
    : nominal_(nominal),
      model_(nominal.model),
      config_(std::move(config)),
      filter_(config_.gains.lambda, config_.dt),
      adaptation_(adaptation_gains(config_.gains), kinematics::kinematic_parameters(nominal.model), config_.gamma_lower,
                  config_.gamma_upper),
      tde_(config_.dt, config_.gains.tde_cutoff_hz),
      recursive_(config_.gains.k4, config_.gains.k4_forgetting_time, config_.dt) {
  const AdaptiveTdeGains& g = config_.gains;
  for (int j = 0; j < core::kDof; ++j) {
    model_.joints[static_cast<std::size_t>(j)].armature += g.armature_fraction * config_.armature[j];
  }
  if (!(g.k1 > 0 && g.k2 > 0 && g.k3 >= 0 && g.beta > 0 && g.k4 >= 0 && g.null_space_gain >= 0)) {
    throw InputError("adaptive TDE: k1, k2, β must be positive, k3, k4 and k_n not negative");
  }
  const Vector5 gamma0 = kinematics::kinematic_parameters(nominal.model);
  if (!(gamma0.array() >= config_.gamma_lower.array()).all() ||
      !(gamma0.array() <= config_.gamma_upper.array()).all()) {
    throw InputError("adaptive TDE: the nominal kinematic parameters lie outside the adaptation bounds");
  }
}

void AdaptiveTdeController::apply_gamma() noexcept {
  const Vector5& g = adaptation_.gamma_hat();
  model_.joints[kinematics::kUpperArmJoint - 1].dh.d = g[kinematics::kUpperArm];
  model_.joints[kinematics::kForearmJoint - 1].dh.d = g[kinematics::kForearm];
  model_.T_link7_tool.translation() = g.tail<3>();
}

kinematics::Matrix35 AdaptiveTdeController::camera_position_regressor(const Vector7& q) noexcept {
  kinematics::forward_kinematics(model_, q, sample_frames_);
  return config_.T_cam_base.linear() * kinematics::position_regressor(sample_frames_);
}

void AdaptiveTdeController::reset(const Vector7& q, const Isometry3& T_cam_ee) noexcept {
  sample_W_ = camera_position_regressor(q);
  sample_x_ = T_cam_ee.translation();
  sample_error_.setZero();
  sample_t_capture_ = -1.0;
  filter_.reset(sample_W_, sample_x_);
  tde_.reset();
  recursive_.reset();
  U_previous_.setZero();
  f_previous_.setZero();
}

Isometry3 AdaptiveTdeController::predicted_pose(const Vector7& q) noexcept {
  apply_gamma();
  kinematics::Frames frames;
  kinematics::forward_kinematics(model_, q, frames);
  return config_.T_cam_base * frames.T_base_tool;
}

AdaptiveDiagnostics AdaptiveTdeController::diagnostics() const noexcept {
  AdaptiveDiagnostics d;
  d.gamma_hat = adaptation_.gamma_hat();
  d.H_hat = tde_.H_hat();
  d.eps_hat = recursive_.eps_hat();
  d.prediction_error = adaptation_.prediction_error();
  d.manipulability = manipulability_;
  return d;
}

ControlStatus AdaptiveTdeController::update(const CartesianInput& in, Vector7& tau) noexcept {
  return config_.task == CartesianTask::kPosition ? step<3>(in, tau) : step<6>(in, tau);
}

template <int M>
ControlStatus AdaptiveTdeController::step(const CartesianInput& in, Vector7& tau) noexcept {
  using VectorM = Eigen::Matrix<double, M, 1>;
  using MatrixM = Eigen::Matrix<double, M, M>;
  using MatrixM7 = Eigen::Matrix<double, M, core::kDof>;
  using Matrix7M = Eigen::Matrix<double, core::kDof, M>;
  const AdaptiveTdeGains& g = config_.gains;
  const Vector7& q = in.state.q;
  const Vector7& dq = in.state.dq;

  // The estimated kinematics, in the camera frame through the calibrated rotation.
  apply_gamma();
  kinematics::forward_kinematics(model_, q, frames_);
  const Matrix3 R = config_.T_cam_base.linear();
  const core::Matrix67 J_base = kinematics::tool_jacobian(frames_);
  const core::Matrix67 J_dot_base = kinematics::tool_jacobian_derivative(frames_, dq);
  core::Matrix67 J_cam;
  core::Matrix67 J_dot_cam;
  J_cam << R * J_base.topRows<3>(), R * J_base.bottomRows<3>();
  J_dot_cam << R * J_dot_base.topRows<3>(), R * J_dot_base.bottomRows<3>();
  MatrixM7 J = J_cam.topRows<M>();
  MatrixM7 J_dot = J_dot_cam.topRows<M>();
  if constexpr (M == 6) {
    // The pose task's orientation rows in metres: the displacement of a point kOrientationLength
    // from the hand for a small rotation. With rotations in radians, the same k1, k2, k3 and β
    // would make the orientation loop (1/L)² ≈ 100 times stiffer than the position loop, which
    // the delayed loop cannot carry.
    J.template bottomRows<3>() *= kOrientationLength;
    J_dot.template bottomRows<3>() *= kOrientationLength;
  }
  const kinematics::Matrix35 Q = R * kinematics::velocity_regressor(frames_, dq);  // eq. (5), camera frame

  // Errors (9), required velocity (10, 11), sliding surface (13).
  const Vector3 x_hat = in.T_cam_ee.translation();
  VectorM e;
  VectorM xd_dot;
  VectorM xd_ddot;
  e.template head<3>() = x_hat - in.reference.x;
  xd_dot.template head<3>() = in.reference.dx;
  xd_ddot.template head<3>() = in.reference.ddx;
  if constexpr (M == 6) {
    const Eigen::AngleAxisd error(in.T_cam_ee.linear() * in.reference.R.transpose());
    e.template tail<3>() = kOrientationLength * error.angle() * error.axis();
    xd_dot.template tail<3>().setZero();  // the orientation is held
    xd_ddot.template tail<3>().setZero();
  }
  const VectorM e_dot = J * dq - xd_dot;  // ė̂_x from the estimated Jacobian (12)
  const VectorM xr_dot = xd_dot - g.beta * e;
  const VectorM xr_ddot = xd_ddot - g.beta * e_dot;
  const VectorM s_x = e_dot + g.beta * e;

  // Ĵ⁺ (15) and its time derivative for (16): d/dt [Jᵀ A⁻¹] = J̇ᵀ A⁻¹ − J⁺ Ȧ A⁻¹, A = J Jᵀ + λ² I.
  kinematics::PseudoInverse<M> pinv;
  kinematics::damped_pseudo_inverse<M>(J, g.damping, pinv);
  manipulability_ = pinv.manipulability;
  const Matrix7M& J_pinv = pinv.J_pinv;
  const MatrixM A = J * J.transpose() + pinv.damping * pinv.damping * MatrixM::Identity();
  const MatrixM A_inv = Eigen::LLT<MatrixM>(A).solve(MatrixM::Identity());
  const MatrixM A_dot = J_dot * J.transpose() + J * J_dot.transpose();
  const Matrix7M J_pinv_dot = J_dot.transpose() * A_inv - J_pinv * A_dot * A_inv;

  // Null space: pull the redundant degrees toward the posture.
  const core::Matrix7 N = core::Matrix7::Identity() - J_pinv * J;
  const core::Matrix7 N_dot = -(J_pinv_dot * J + J_pinv * J_dot);
  const Vector7 nu = g.null_space_gain * (config_.q_posture - q);
  const Vector7 nu_dot = -g.null_space_gain * dq;
  const Vector7 eta_r_dot = J_pinv * xr_dot + N * nu;                                           // (15)
  const Vector7 eta_r_ddot = J_pinv * xr_ddot + J_pinv_dot * xr_dot + N_dot * nu + N * nu_dot;  // (16)
  const Vector7 s = dq - eta_r_dot;                                                             // (17)

  // Known dynamics: f = M0⁻¹ (−C0 q̇ − G0) (3).
  const core::Matrix7 M0 = kinematics::mass_matrix(model_, frames_);
  const Vector7 bias = kinematics::coriolis_torque(model_, frames_, dq) + kinematics::gravity_torque(model_, frames_);
  const Vector7 f = Eigen::LLT<core::Matrix7>(M0).solve(-bias);

  const Vector7& H_hat = tde_.update(dq, f_previous_, U_previous_);                                              // (24)
  const Vector7 eps_hat = g.k4 > 0.0 ? recursive_.update(s) : Vector7::Zero();                                   // (25)
  const Vector7 U = -J.transpose() * (g.k1 * e + g.k2 * e_dot + g.k3 * s_x) + eta_r_ddot - f - H_hat - eps_hat;  // (23)
  tau = M0 * U;                                                                                                  // (27)
  U_previous_ = U;
  f_previous_ = f;

  // Kinematic adaptation on the position rows (22). The filter sees the camera's measurement and
  // the joints at its capture, held between frames (filtered_regressor.hpp says why).
  if (in.camera.valid && in.camera.t_capture != sample_t_capture_) {
    sample_t_capture_ = in.camera.t_capture;
    sample_W_ = camera_position_regressor(in.camera.q);
    sample_x_ = in.camera.x;
    sample_error_ = in.camera.x - in.camera.x_reference;
  }
  filter_.update(sample_W_, sample_x_);
  // The tracking term of (22) takes the camera's own error at capture, not the fused e_x: the
  // fused estimate carries the joints' motion since capture through γ̂, so ∂e_x/∂γ̂ ≈ Q·latency
  // and e_x fed back into γ̂ closes a loop on the estimate itself rather than on the arm. Either
  // way this term passes through the camera's 75–110 ms delay, which bounds k_f from below
  // (docs/results.md, "Seed 001 gains").
  adaptation_.update(filter_.phi(), filter_.z(), Q, sample_error_, in.dt);
  return tau.allFinite() ? ControlStatus::kOk : ControlStatus::kNonFinite;
}

template ControlStatus AdaptiveTdeController::step<3>(const CartesianInput&, Vector7&) noexcept;
template ControlStatus AdaptiveTdeController::step<6>(const CartesianInput&, Vector7&) noexcept;

}  // namespace exoservo::control
