// The arm model: modified Denavit–Hartenberg chain (Craig's convention, seed 001 Table 1), joint
// workspace and actuator limits (Table 2; limits estimated, see docs/model.md), link inertial
// parameters (Table 3, inertias estimated), the tool frame and gravity.
//
// The model is an immutable value: algorithms are free functions taking `const RobotModel&` and
// writing into a caller-owned workspace (pinocchio's Model/Data split).
#pragma once

#include <array>
#include <string>

#include "exoservo/core/types.hpp"

namespace exoservo::kinematics {

using core::Isometry3;
using core::kDof;
using core::Matrix3;
using core::Vector3;
using core::Vector7;

/// One row of the modified DH table: T_{i-1,i} = RotX(alpha) · TransX(a) · RotZ(q_i + theta_offset)
/// · TransZ(d). Joint i rotates about z_i; alpha and a belong to the previous link (Craig 1989).
struct DhRow {
  double alpha = 0.0;         ///< α_{i-1}, rad
  double a = 0.0;             ///< a_{i-1}, m
  double d = 0.0;             ///< d_i, m
  double theta_offset = 0.0;  ///< constant added to q_i, rad (joint 6: −π/2)
};

/// Inertial parameters of a rigid body, expressed in the frame of the link it belongs to.
struct RigidBody {
  double mass = 0.0;                  ///< kg
  Vector3 com = Vector3::Zero();      ///< centre of mass in the link frame, m
  Matrix3 inertia = Matrix3::Zero();  ///< inertia tensor about the centre of mass, link axes, kg·m²
};

/// Workspace and actuator limits of one joint.
struct JointLimits {
  double lower = 0.0;         ///< rad
  double upper = 0.0;         ///< rad
  double max_velocity = 0.0;  ///< rad/s
  double max_torque = 0.0;    ///< N·m, continuous rating at the joint
};

struct Joint {
  std::string name;    ///< e.g. "shoulder_horizontal"
  std::string motion;  ///< therapist's words, e.g. "shoulder horizontal flexion/extension"
  DhRow dh;
  JointLimits limits;
  RigidBody link;  ///< the link that joint i moves (frame i), including attached bodies
  /// Motor rotor inertia reflected through the gear, J_rotor N², kg·m². It adds to M_ii only
  /// (the rotor spins about its own axis at N q̇_i; gyroscopic coupling of the rotors is neglected).
  double armature = 0.0;
};

struct RobotModel {
  std::string name;
  std::string source;  ///< file it was loaded from, for messages ("" if built in code)
  std::array<Joint, kDof> joints;
  Isometry3 T_link7_tool = Isometry3::Identity();  ///< tool (hand) frame in frame 7
  /// Gravity acceleration expressed in frame 0 (base), m/s². For the ETS-MARSE z0 points down.
  Vector3 gravity = Vector3::Zero();
};

/// Throws InputError unless every number is finite, masses are ≥ 0, inertia tensors are
/// symmetric, positive semi-definite and satisfy the triangle inequality, and limits are ordered.
void validate(const RobotModel& model);

/// True when q lies inside every joint's workspace (inclusive).
bool within_workspace(const RobotModel& model, const Vector7& q) noexcept;

/// Combines two bodies expressed in the same link frame into one (parallel-axis theorem).
RigidBody combine(const RigidBody& a, const RigidBody& b);

/// The model with `body` rigidly attached to link `link` (1..7), e.g. a held object.
RobotModel with_attached_body(const RobotModel& model, int link, const RigidBody& body);

/// The simplified nominal model the papers used: only the diagonal of each inertia tensor
/// (Rahman et al., seed 000 §IV, first simplification).
RobotModel with_diagonal_inertias(const RobotModel& model);

/// The model with each joint's reflected rotor inertia (armature) taken from `robot_file`: the
/// drives' datasheet value, which a link-only nominal model leaves out.
RobotModel with_armature_of(const RobotModel& model, const RobotModel& robot_file);

/// Each joint's reflected rotor inertia (Joint::armature), kg·m².
core::Vector7 armature_of(const RobotModel& model) noexcept;

/// Inertia tensor of a uniform solid cylinder of the given mass, radius and length, about its
/// centre, with its axis along `axis` (0 = x, 1 = y, 2 = z).
Matrix3 solid_cylinder_inertia(double mass, double radius, double length, int axis);

}  // namespace exoservo::kinematics
