#include "exoservo/kinematics/robot_file.hpp"

#include <Eigen/Eigenvalues>

#include <cctype>
#include <map>

#include "exoservo/core/config_node.hpp"
#include "exoservo/core/error.hpp"

namespace exoservo::kinematics {
namespace {

using core::ConfigNode;
using core::deg_to_rad;

constexpr double kMaxLength = 2.0;  // m; nothing on an arm exoskeleton is longer

using LengthTable = std::map<std::string, double>;

LengthTable read_lengths(const ConfigNode& node) {
  LengthTable lengths;
  for (const std::string& name : node.keys()) {
    lengths[name] = node.at(name).as_double_in(0.0, kMaxLength);
  }
  return lengths;
}

double read_length(const ConfigNode& node, const LengthTable& lengths) {
  if (node.is_scalar()) {
    const std::string text = node.as_string();
    const auto named = lengths.find(text);
    if (named != lengths.end()) {
      return named->second;
    }
    if (!text.empty() && (std::isalpha(static_cast<unsigned char>(text[0])) || text[0] == '_')) {
      std::string known;
      for (const auto& entry : lengths) {
        known += (known.empty() ? "" : ", ") + entry.first;
      }
      node.fail("unknown length name (lengths_m defines: " + known + ")");
    }
  }
  return node.as_double_in(-kMaxLength, kMaxLength);
}

DhRow read_dh(const ConfigNode& node, const LengthTable& lengths) {
  node.allow_only({"alpha_deg", "a_m", "d_m", "theta_offset_deg"});
  DhRow dh;
  dh.alpha = deg_to_rad(node.at("alpha_deg").as_double_in(-180.0, 180.0));
  dh.a = node.at("a_m").as_double_in(-kMaxLength, kMaxLength);
  dh.d = read_length(node.at("d_m"), lengths);
  dh.theta_offset = deg_to_rad(node.at("theta_offset_deg").as_double_in(-180.0, 180.0));
  return dh;
}

Matrix3 read_inertia(const ConfigNode& node) {
  const std::vector<double> v = node.as_doubles(6);
  for (std::size_t i = 0; i < 6; ++i) {
    node[i].as_double_in(-10.0, 10.0);
  }
  Matrix3 inertia;
  // clang-format off
  inertia << v[0], v[3], v[4],
             v[3], v[1], v[5],
             v[4], v[5], v[2];
  // clang-format on
  const Eigen::SelfAdjointEigenSolver<Matrix3> eig(inertia, Eigen::EigenvaluesOnly);
  const Vector3 p = eig.eigenvalues();
  const double tol = 1e-12 * std::max(1.0, p.cwiseAbs().maxCoeff());
  if (p.minCoeff() < -tol) {
    node.fail("inertia tensor is not positive semi-definite");
  }
  if (p[0] > p[1] + p[2] + tol || p[1] > p[0] + p[2] + tol || p[2] > p[0] + p[1] + tol) {
    node.fail("inertia tensor breaks the triangle inequality (no rigid body has it)");
  }
  return inertia;
}

RigidBody read_link(const ConfigNode& node) {
  node.allow_only({"mass_kg", "com_m", "inertia_kgm2"});
  RigidBody body;
  body.mass = node.at("mass_kg").as_double_in(0.0, 50.0);
  const ConfigNode com = node.at("com_m");
  body.com = com.as_vector3();
  for (std::size_t i = 0; i < 3; ++i) {
    com[i].as_double_in(-kMaxLength, kMaxLength);
  }
  body.inertia = read_inertia(node.at("inertia_kgm2"));
  return body;
}

Joint read_joint(const ConfigNode& node, const LengthTable& lengths) {
  node.allow_only(
      {"name", "motion", "dh", "workspace_deg", "max_velocity_deg_s", "max_torque_nm", "armature_kgm2", "link"});
  Joint joint;
  joint.name = node.at("name").as_string();
  if (joint.name.empty()) {
    node.at("name").fail("joint name must not be empty");
  }
  if (const auto motion = node.find("motion")) {
    joint.motion = motion->as_string();
  }
  joint.dh = read_dh(node.at("dh"), lengths);
  const ConfigNode workspace = node.at("workspace_deg");
  workspace.expect_size(2);
  const double lower = workspace[0].as_double_in(-180.0, 180.0);
  const double upper = workspace[1].as_double_in(-180.0, 180.0);
  if (!(lower < upper)) {
    workspace.fail("workspace must be [lower, upper] with lower < upper");
  }
  joint.limits.lower = deg_to_rad(lower);
  joint.limits.upper = deg_to_rad(upper);
  joint.limits.max_velocity = deg_to_rad(node.at("max_velocity_deg_s").as_double_in(1e-3, 1000.0));
  joint.limits.max_torque = node.at("max_torque_nm").as_double_in(1e-3, 500.0);
  joint.armature = node.at("armature_kgm2").as_double_in(0.0, 50.0);
  joint.link = read_link(node.at("link"));
  return joint;
}

Isometry3 read_tool(const ConfigNode& node) {
  node.allow_only({"translation_m", "rpy_deg"});
  const ConfigNode translation = node.at("translation_m");
  const Vector3 t = translation.as_vector3();
  for (std::size_t i = 0; i < 3; ++i) {
    translation[i].as_double_in(-kMaxLength, kMaxLength);
  }
  const ConfigNode rpy_node = node.at("rpy_deg");
  const Vector3 rpy = rpy_node.as_vector3();
  for (std::size_t i = 0; i < 3; ++i) {
    rpy_node[i].as_double_in(-180.0, 180.0);
  }
  // Roll, pitch, yaw about the fixed x, y, z axes: R = Rz(yaw) Ry(pitch) Rx(roll).
  Isometry3 T = Isometry3::Identity();
  T.linear() = (Eigen::AngleAxisd(deg_to_rad(rpy[2]), Vector3::UnitZ()) *
                Eigen::AngleAxisd(deg_to_rad(rpy[1]), Vector3::UnitY()) *
                Eigen::AngleAxisd(deg_to_rad(rpy[0]), Vector3::UnitX()))
                   .toRotationMatrix();
  T.translation() = t;
  return T;
}

}  // namespace

RobotModel parse_robot_model(const ConfigNode& root) {
  root.allow_only({"name", "lengths_m", "gravity_mps2", "tool", "joints"});
  RobotModel model;
  model.source = root.file();
  model.name = root.at("name").as_string();
  LengthTable lengths;
  if (const auto node = root.find("lengths_m")) {
    lengths = read_lengths(*node);
  }
  const ConfigNode gravity = root.at("gravity_mps2");
  model.gravity = gravity.as_vector3();
  if (model.gravity.norm() > 20.0) {
    gravity.fail("gravity must not exceed 20 m/s² in magnitude");
  }
  model.T_link7_tool = read_tool(root.at("tool"));
  const ConfigNode joints = root.at("joints");
  joints.expect_size(static_cast<std::size_t>(kDof));
  for (std::size_t i = 0; i < static_cast<std::size_t>(kDof); ++i) {
    model.joints[i] = read_joint(joints[i], lengths);
  }
  validate(model);
  return model;
}

RobotModel load_robot_model(const std::string& path) { return parse_robot_model(core::ConfigNode::load_file(path)); }

}  // namespace exoservo::kinematics
