// The controllers' common interface (ros2_control's split): construction configures and may
// allocate or throw; update() runs once per tick, is noexcept, allocates nothing and returns a
// status. Everything that crosses the interface is a fixed-size value.
#pragma once

#include <memory>
#include <string>

#include "exoservo/control/trajectory.hpp"
#include "exoservo/core/types.hpp"
#include "exoservo/kinematics/robot_model.hpp"

namespace exoservo::control {

/// What a controller knows of the robot: a nominal model that differs from the real one.
struct NominalModel {
  kinematics::RobotModel model;
  Vector7 coulomb = Vector7::Zero();  ///< Coulomb friction estimate c of Rahman et al. eq. (2), N·m
  /// Velocity over which sgn(q̇) in eq. (2) is smoothed (tanh(q̇/v)) so encoder noise around zero
  /// speed does not chatter the friction term, rad/s.
  double coulomb_smoothing = 0.02;
};

struct ControlInput {
  core::RobotState state;      ///< measured: t, q, dq, last applied tau
  TrajectorySample reference;  ///< q_d, q̇_d, q̈_d
  double dt = 0.0005;          ///< tick period, s
};

enum class ControlStatus { kOk, kNonFinite };

class JointController {
 public:
  virtual ~JointController() = default;
  virtual const std::string& name() const noexcept = 0;
  /// Clears integrators and filters; called before the first tick.
  virtual void reset() noexcept = 0;
  /// Writes the joint torque command (N·m). Real-time safe.
  virtual ControlStatus update(const ControlInput& input, Vector7& tau) noexcept = 0;
};

}  // namespace exoservo::control
