// The tick body of a Cartesian session (shared by `sim` and `run`): camera measurements come in
// through offer() (the loop's mailbox), the fusion predicts the hand between and behind frames,
// the controller closes the loop in the camera frame, the supervisor checks and limits.
//
// Phases. Acquiring: until the camera has seen the hand, the joints hold the rest posture (PD plus
// nominal gravity) and nothing moves. Settling: from the first fused estimate x0 the controller
// holds x_d = x0 for `settle_time`. Exercising: x_d(t) = x0 + R_cam_base · offset(t − t0), the
// exercise's path mapped once into the camera frame through the calibration. Holding: the camera
// was lost for longer than the fusion tolerates; the joints hold their posture of that moment for
// the rest of the session (a therapist restarts the exercise), reported as an event.
#pragma once

#include <memory>

#include "exoservo/adaptive/camera_fusion.hpp"
#include "exoservo/control/cartesian_controller.hpp"
#include "exoservo/control/robot_driver.hpp"
#include "exoservo/control/supervisor.hpp"
#include "exoservo/core/session_log.hpp"

namespace exoservo::control {

enum class CartesianPhase : int { kAcquiring = 0, kSettling, kExercising, kHolding };

const char* to_string(CartesianPhase phase) noexcept;

struct CartesianTickConfig {
  double dt = 0.0005;
  double settle_time = 1.0;                      ///< s at x0 before the path starts
  Isometry3 T_cam_base = Isometry3::Identity();  ///< the calibration
  Vector7 hold_kp = Vector7::Constant(200.0);    ///< N·m/rad, joint hold while acquiring or lost
  Vector7 hold_kd = Vector7::Constant(20.0);     ///< N·m·s/rad
};

class CartesianTherapyTick {
 public:
  CartesianTherapyTick(CartesianExercise exercise, std::unique_ptr<CartesianController> controller,
                       SafetySupervisor supervisor, adaptive::CameraFusion fusion, kinematics::RobotModel nominal,
                       CartesianTickConfig config);

  /// A camera measurement that arrived at loop time t_now (T_cam_tag: the bundle = the hand).
  void offer(double t_now, const core::PoseMeasurement& m) noexcept;
  /// One tick at loop time t.
  void operator()(double t, RobotDriver& driver, core::TickSample& sample) noexcept;

  CartesianPhase phase() const noexcept { return phase_; }
  double exercise_start() const noexcept { return t0_; }  ///< when the path started (−1 before)
  const CartesianPath& path() const noexcept { return path_; }
  const CartesianController& controller() const noexcept { return *controller_; }
  const SafetySupervisor& supervisor() const noexcept { return supervisor_; }
  const adaptive::CameraFusion& fusion() const noexcept { return fusion_; }
  /// True once the path has run to its end and the hand has settled for settle_time.
  bool finished(double t) const noexcept;

 private:
  Vector7 hold_torque(const core::RobotState& s, const Vector7& q_hold) noexcept;

  CartesianExercise exercise_;
  CartesianPath path_;
  std::unique_ptr<CartesianController> controller_;
  SafetySupervisor supervisor_;
  adaptive::CameraFusion fusion_;
  kinematics::RobotModel nominal_;
  CartesianTickConfig config_;
  CartesianPhase phase_ = CartesianPhase::kAcquiring;
  double t_settle_ = -1.0;
  double t0_ = -1.0;
  Vector3 x0_ = Vector3::Zero();
  Matrix3 R0_ = Matrix3::Identity();
  Vector7 q_hold_ = Vector7::Zero();
  kinematics::Frames frames_;
};

}  // namespace exoservo::control
