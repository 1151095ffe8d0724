// Controllers that close the loop in the camera frame (Brahmi et al. 2018). Same split as
// JointController: configure at construction, update() real-time safe.
#pragma once

#include <string>

#include "exoservo/control/cartesian_exercise.hpp"
#include "exoservo/control/controller.hpp"

namespace exoservo::control {

using core::Isometry3;
using core::Matrix3;
using core::Vector3;

/// The reference in the camera frame: x_d, ẋ_d, ẍ_d and, for the pose task, the orientation.
struct CartesianReference {
  Vector3 x = Vector3::Zero();
  Vector3 dx = Vector3::Zero();
  Vector3 ddx = Vector3::Zero();
  Matrix3 R = Matrix3::Identity();  ///< desired hand orientation (pose task); held constant
};

/// The last camera measurement the fusion used and the joints at its capture (held between frames).
struct CameraSample {
  bool valid = false;
  double t_capture = 0.0;
  Vector3 x = Vector3::Zero();            ///< tracked point, camera frame, m
  Vector7 q = Vector7::Zero();            ///< joints at t_capture
  Vector3 x_reference = Vector3::Zero();  ///< x_d at t_capture, camera frame
};

struct CartesianInput {
  core::RobotState state;
  CartesianReference reference;
  Isometry3 T_cam_ee = Isometry3::Identity();  ///< the fused estimate of the hand's pose
  CameraSample camera;
  double dt = 0.0005;
};

/// What an adaptive controller exposes for the log and the report.
struct AdaptiveDiagnostics {
  Eigen::Matrix<double, 5, 1> gamma_hat = Eigen::Matrix<double, 5, 1>::Zero();
  Vector7 H_hat = Vector7::Zero();
  Vector7 eps_hat = Vector7::Zero();
  double prediction_error = 0.0;  ///< ‖φ γ̂ − z‖, m/s
  double manipulability = 0.0;
};

class CartesianController {
 public:
  virtual ~CartesianController() = default;
  virtual const std::string& name() const noexcept = 0;
  /// Clears estimators and filters; the hand is at `T_cam_ee` with the joints at q.
  virtual void reset(const Vector7& q, const Isometry3& T_cam_ee) noexcept = 0;
  virtual ControlStatus update(const CartesianInput& input, Vector7& tau) noexcept = 0;
  /// The tracked point's pose in the camera frame by the controller's estimated kinematics (the
  /// fusion's prediction between camera frames).
  virtual Isometry3 predicted_pose(const Vector7& q) noexcept = 0;
  virtual AdaptiveDiagnostics diagnostics() const noexcept = 0;
};

}  // namespace exoservo::control
