// The control laws' one interface (ros2_control's split): construction configures and may
// allocate or throw; reset(), update() and adapt() run in the tick, are noexcept, allocate nothing
// and return a status. Joint-space laws (seed 000) follow the joint reference, Cartesian ones
// (seed 001) the hand reference in the camera frame; both read the tick's one evaluation of the
// estimated model (adaptive::EstimatedKinematics) instead of running kinematics of their own.
#pragma once

#include <string>

#include "exoservo/adaptive/camera_fusion.hpp"
#include "exoservo/adaptive/estimated_kinematics.hpp"
#include "exoservo/control/task_space.hpp"
#include "exoservo/control/trajectory.hpp"
#include "exoservo/core/types.hpp"
#include "exoservo/kinematics/robot_model.hpp"

namespace exoservo::control {

using core::Isometry3;
using core::Matrix3;
using core::Vector3;
using kinematics::Vector5;

/// What a controller knows of the robot: a nominal model that differs from the real one.
struct NominalModel {
  kinematics::RobotModel model;
  Vector7 coulomb = Vector7::Zero();  ///< Coulomb friction estimate c of Rahman et al. eq. (2), N·m
  /// Velocity over which sgn(q̇) in eq. (2) is smoothed (tanh(q̇/v)) so encoder noise around zero
  /// speed does not chatter the friction term, rad/s.
  double coulomb_smoothing = 0.02;
  /// γ̂'s start, where the adaptive laws' bounds are centred and the loop's γ̂ begins
  /// (adaptive::EstimatedKinematics::start_gamma).
  Vector5 gamma_start() const noexcept { return adaptive::EstimatedKinematics::start_gamma(model); }
};

/// The hand reference in the camera frame: x_d, ẋ_d, ẍ_d and, for the pose task, the orientation.
struct CartesianReference {
  Vector3 x = Vector3::Zero();
  Vector3 dx = Vector3::Zero();
  Vector3 ddx = Vector3::Zero();
  Matrix3 R = Matrix3::Identity();  ///< desired hand orientation (pose task); held constant
};

/// The camera's last word, as the adaptation needs it (held between frames).
struct CameraSample {
  const adaptive::CameraAnchor* anchor = nullptr;  ///< the fusion's; nullptr before the first
  Vector3 x_reference = Vector3::Zero();           ///< x_d at the anchor's capture, camera frame
};

struct ControlInput {
  /// measured: t, q (the encoders), last applied tau; dq the driver's velocity, or the loop's
  /// joint observer's when the session turns it on (adaptive/joint_observer.hpp)
  core::RobotState state;
  Vector7 ddq = Vector7::Zero();  ///< the acceleration over the last tick (observer, or dq differenced), rad/s²
  Vector7 tau_sent = Vector7::Zero();  ///< the torque the supervisor sent last tick (after its limits), N·m
  TrajectorySample joint_reference;   ///< q_d, q̇_d, q̈_d (joint tasks)
  CartesianReference cartesian_reference;  ///< (Cartesian tasks)
  Isometry3 T_cam_tool = Isometry3::Identity();  ///< the fused hand pose (camera frame)
  CameraSample camera;
  double dt = 0.0005;  ///< tick period, s
};

enum class ControlStatus { kOk, kNonFinite };

/// What an adaptive controller exposes for the log and the report.
struct AdaptiveDiagnostics {
  Vector7 H_hat = Vector7::Zero();
  Vector7 eps_hat = Vector7::Zero();
  double prediction_error = 0.0;  ///< ‖φ γ̂ − z‖, m/s
  double manipulability = 0.0;
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual const std::string& name() const noexcept = 0;
  virtual TaskSpace space() const noexcept = 0;
  /// Clears integrators, filters and estimators; called when the law takes over the arm.
  virtual void reset(const ControlInput& input, const adaptive::EstimatedKinematics& model) noexcept = 0;
  /// The control law: the joint torque command, N·m. `model` is evaluated at input.state.q.
  virtual ControlStatus update(const ControlInput& input, const adaptive::EstimatedKinematics& model,
                               Vector7& tau) noexcept = 0;
  /// The adaptation law, after the command has been sent: writes the new estimate of the kinematic
  /// parameters into `gamma` (which holds the current one), for the tick to apply; kNonFinite when
  /// it is not finite (the tick then keeps the old one and stops the exercise). Laws that do not
  /// adapt leave it. `command_applied`: the supervisor, running, sent this tick's command as the
  /// law computed it (no saturation, no rate limit); an update driven by the command's effect on
  /// the arm (a dynamic estimate) must skip the other ticks, or it learns the limiter (windup).
  virtual ControlStatus adapt(const ControlInput& /*input*/, const adaptive::EstimatedKinematics& /*model*/,
                              bool /*command_applied*/, Vector5& /*gamma*/) noexcept {
    return ControlStatus::kOk;
  }
  virtual AdaptiveDiagnostics diagnostics() const noexcept { return {}; }
};

}  // namespace exoservo::control
