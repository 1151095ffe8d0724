#include "exoservo/kinematics/robot_model.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <string>

#include "exoservo/core/error.hpp"

namespace exoservo::kinematics {
namespace {

[[noreturn]] void invalid(const RobotModel& model, const std::string& what) {
  const std::string where = model.source.empty() ? model.name : model.source;
  throw InputError("robot model '" + where + "': " + what);
}

// A physical inertia tensor about the centre of mass: symmetric, principal moments ≥ 0 and each
// no larger than the sum of the other two (triangle inequality).
bool physically_consistent(const Matrix3& inertia) {
  if (!inertia.allFinite() || !inertia.isApprox(inertia.transpose(), 1e-12)) {
    return false;
  }
  const Eigen::SelfAdjointEigenSolver<Matrix3> eig(inertia, Eigen::EigenvaluesOnly);
  const Vector3 p = eig.eigenvalues();
  const double tol = 1e-12 * std::max(1.0, p.cwiseAbs().maxCoeff());
  return p.minCoeff() >= -tol && p[0] <= p[1] + p[2] + tol && p[1] <= p[0] + p[2] + tol && p[2] <= p[0] + p[1] + tol;
}

}  // namespace

void validate(const RobotModel& model) {
  for (int i = 0; i < kDof; ++i) {
    const Joint& j = model.joints[static_cast<std::size_t>(i)];
    const std::string id = "joint " + std::to_string(i + 1) + " (" + j.name + ")";
    if (!std::isfinite(j.dh.alpha) || !std::isfinite(j.dh.a) || !std::isfinite(j.dh.d) ||
        !std::isfinite(j.dh.theta_offset)) {
      invalid(model, id + ": DH parameters must be finite");
    }
    if (!(j.limits.lower < j.limits.upper)) {
      invalid(model, id + ": workspace lower limit must be below the upper limit");
    }
    if (!(j.limits.max_velocity > 0.0) || !(j.limits.max_torque > 0.0)) {
      invalid(model, id + ": velocity and torque limits must be positive");
    }
    if (!(j.link.mass >= 0.0) || !std::isfinite(j.link.mass) || !j.link.com.allFinite()) {
      invalid(model, id + ": link mass must be ≥ 0 and the centre of mass finite");
    }
    if (!(j.armature >= 0.0) || !std::isfinite(j.armature)) {
      invalid(model, id + ": armature must be ≥ 0");
    }
    if (!physically_consistent(j.link.inertia)) {
      invalid(model, id + ": link inertia is not a physical inertia tensor");
    }
  }
  if (!model.gravity.allFinite() || !model.T_link7_tool.matrix().allFinite()) {
    invalid(model, "gravity and tool frame must be finite");
  }
}

bool within_workspace(const RobotModel& model, const Vector7& q) noexcept {
  for (int i = 0; i < kDof; ++i) {
    const JointLimits& l = model.joints[static_cast<std::size_t>(i)].limits;
    if (!(q[i] >= l.lower && q[i] <= l.upper)) {
      return false;
    }
  }
  return true;
}

RigidBody combine(const RigidBody& a, const RigidBody& b) {
  RigidBody out;
  out.mass = a.mass + b.mass;
  if (out.mass <= 0.0) {
    return out;
  }
  out.com = (a.mass * a.com + b.mass * b.com) / out.mass;
  // Parallel-axis theorem: I_about_c = I_com + m (|r|² 1 − r rᵀ), r from the new centre.
  const auto shifted = [&out](const RigidBody& body) {
    const Vector3 r = body.com - out.com;
    return Matrix3(body.inertia + body.mass * (r.squaredNorm() * Matrix3::Identity() - r * r.transpose()));
  };
  out.inertia = shifted(a) + shifted(b);
  return out;
}

RobotModel with_attached_body(const RobotModel& model, int link, const RigidBody& body) {
  if (link < 1 || link > kDof) {
    throw InputError("with_attached_body: link must be 1.." + std::to_string(kDof) + ", got " + std::to_string(link));
  }
  if (!(body.mass >= 0.0) || !body.com.allFinite() || !physically_consistent(body.inertia)) {
    throw InputError("with_attached_body: the body's mass, centre of mass or inertia is not physical");
  }
  RobotModel out = model;
  RigidBody& target = out.joints[static_cast<std::size_t>(link - 1)].link;
  target = combine(target, body);
  return out;
}

RobotModel with_diagonal_inertias(const RobotModel& model) {
  RobotModel out = model;
  for (Joint& j : out.joints) {
    j.link.inertia = Matrix3(j.link.inertia.diagonal().asDiagonal());
  }
  return out;
}

RobotModel with_armature_of(const RobotModel& model, const RobotModel& robot_file) {
  if (model.joints.size() != robot_file.joints.size()) {
    throw InputError("with_armature_of: " + robot_file.name + " has " + std::to_string(robot_file.joints.size()) +
                     " joints, the model " + std::to_string(model.joints.size()));
  }
  RobotModel out = model;
  for (std::size_t i = 0; i < out.joints.size(); ++i) {
    out.joints[i].armature = robot_file.joints[i].armature;
  }
  return out;
}

core::Vector7 armature_of(const RobotModel& model) noexcept {
  core::Vector7 a = core::Vector7::Zero();
  for (int j = 0; j < core::kDof && j < static_cast<int>(model.joints.size()); ++j) {
    a[j] = model.joints[static_cast<std::size_t>(j)].armature;
  }
  return a;
}

Matrix3 solid_cylinder_inertia(double mass, double radius, double length, int axis) {
  const double axial = 0.5 * mass * radius * radius;
  const double transverse = mass * (3.0 * radius * radius + length * length) / 12.0;
  Matrix3 inertia = transverse * Matrix3::Identity();
  inertia(axis, axis) = axial;
  return inertia;
}

}  // namespace exoservo::kinematics
