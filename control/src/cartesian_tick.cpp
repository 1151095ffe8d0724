#include "exoservo/control/cartesian_tick.hpp"

#include "exoservo/core/error.hpp"
#include "exoservo/kinematics/dynamics.hpp"

namespace exoservo::control {

const char* to_string(CartesianPhase phase) noexcept {
  switch (phase) {
    case CartesianPhase::kAcquiring:
      return "acquiring";
    case CartesianPhase::kSettling:
      return "settling";
    case CartesianPhase::kExercising:
      return "exercising";
    case CartesianPhase::kHolding:
      return "holding (camera lost)";
  }
  return "unknown";
}

CartesianTherapyTick::CartesianTherapyTick(CartesianExercise exercise, std::unique_ptr<CartesianController> controller,
                                           SafetySupervisor supervisor, adaptive::CameraFusion fusion,
                                           kinematics::RobotModel nominal, CartesianTickConfig config)
    : exercise_(std::move(exercise)),
      path_(cartesian_path(exercise_)),
      controller_(std::move(controller)),
      supervisor_(std::move(supervisor)),
      fusion_(fusion),
      nominal_(std::move(nominal)),
      config_(config) {
  if (!controller_) {
    throw InputError("Cartesian tick: no controller");
  }
  q_hold_ = exercise_.rest;
}

void CartesianTherapyTick::offer(double t_now, const core::PoseMeasurement& m) noexcept { fusion_.measure(t_now, m); }

bool CartesianTherapyTick::finished(double t) const noexcept {
  return phase_ == CartesianPhase::kExercising && t - t0_ > path_.duration() + config_.settle_time;
}

Vector7 CartesianTherapyTick::hold_torque(const core::RobotState& s, const Vector7& q_hold) noexcept {
  kinematics::forward_kinematics(nominal_, s.q, frames_);
  return kinematics::gravity_torque(nominal_, frames_) + config_.hold_kp.cwiseProduct(q_hold - s.q) -
         config_.hold_kd.cwiseProduct(s.dq);
}

void CartesianTherapyTick::operator()(double t, RobotDriver& driver, core::TickSample& sample) noexcept {
  core::RobotState state = driver.read();
  state.t = t;
  fusion_.record(t, state.q);
  // The fused hand pose: the last measurement carried forward by the estimated kinematics.
  const Isometry3 predicted_now = controller_->predicted_pose(state.q);
  const Isometry3 T_hat =
      fusion_.estimate(t, predicted_now, [&](const Vector7& q) { return controller_->predicted_pose(q); });
  const Vector3 x_hat = T_hat.translation();
  const adaptive::FusionState fusion_state = fusion_.state();

  if (phase_ == CartesianPhase::kAcquiring && fusion_state == adaptive::FusionState::kTracking) {
    phase_ = CartesianPhase::kSettling;
    t_settle_ = t;
    x0_ = x_hat;
    R0_ = T_hat.linear();
    controller_->reset(state.q, T_hat);
  }
  if (phase_ == CartesianPhase::kSettling && t - t_settle_ >= config_.settle_time) {
    phase_ = CartesianPhase::kExercising;
    t0_ = t;
  }
  if ((phase_ == CartesianPhase::kSettling || phase_ == CartesianPhase::kExercising) &&
      fusion_state == adaptive::FusionState::kLost) {
    phase_ = CartesianPhase::kHolding;
    q_hold_ = state.q;
  }

  CartesianInput input;
  input.state = state;
  input.T_cam_ee = T_hat;
  input.camera.valid = fusion_.has_anchor();
  input.camera.t_capture = fusion_.anchor_capture_time();
  input.camera.x = fusion_.anchor_position();
  input.camera.q = fusion_.anchor_joints();
  input.dt = config_.dt;
  input.reference.x = x0_;
  input.reference.R = R0_;
  const Matrix3 R = config_.T_cam_base.linear();
  if (phase_ == CartesianPhase::kExercising) {
    const PathSample<3> p = path_.sample(t - t0_);
    input.reference.x = x0_ + R * p.q;
    input.reference.dx = R * p.dq;
    input.reference.ddx = R * p.ddq;
  }
  // Where the reference was when the camera captured its last measurement: the camera's own
  // error, which (unlike the fused one) does not move when γ̂ does.
  input.camera.x_reference = x0_;
  if (phase_ == CartesianPhase::kExercising && input.camera.t_capture > t0_) {
    input.camera.x_reference += R * path_.sample(input.camera.t_capture - t0_).q;
  }

  Vector7 command = Vector7::Zero();
  ControlStatus status = ControlStatus::kOk;
  if (phase_ == CartesianPhase::kSettling || phase_ == CartesianPhase::kExercising) {
    status = controller_->update(input, command);
  } else {
    command = hold_torque(state, q_hold_);
  }
  const Vector7 sent = supervisor_.filter(state, command, status == ControlStatus::kOk);
  driver.write(sent);

  sample.t = t;
  sample.q = state.q;
  sample.dq = state.dq;
  sample.q_true = state.q;
  sample.dq_true = state.dq;
  sample.q_ref = q_hold_;
  sample.dq_ref.setZero();
  sample.x_ref = input.reference.x;
  sample.x_measured = x_hat;
  sample.x_true = x_hat;
  sample.R_ref = input.reference.R;
  sample.orientation_error_rad = Eigen::AngleAxisd(T_hat.linear() * input.reference.R.transpose()).angle();
  sample.tau_command = command;
  sample.tau_sent = sent;
  sample.tau_joint = sent;
  sample.safety_state = static_cast<int>(supervisor_.state());
  sample.phase = static_cast<int>(phase_);
  sample.fusion_state = static_cast<int>(fusion_state);
  const AdaptiveDiagnostics d = controller_->diagnostics();
  sample.gamma_hat = d.gamma_hat;
  sample.H_hat = d.H_hat;
  sample.eps_hat = d.eps_hat;
  sample.prediction_error = d.prediction_error;
}

}  // namespace exoservo::control
