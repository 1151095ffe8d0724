// The MJCF text MuJoCo compiles: generated from the robot model so the plant and the controllers
// share one source of truth (the robot file).
#include <cstdio>
#include <string>

#include "exoservo/sim/plant.hpp"

namespace exoservo::sim {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string vec3(const core::Vector3& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

}  // namespace

std::string make_mjcf(const kinematics::RobotModel& model, const PlantConfig& config, const Subject& subject,
                      double dt) {
  std::string xml;
  xml += "<mujoco model=\"" + model.name + "\">\n";
  // boundmass/boundinertia: links 3 and 5 have no mass of their own (Table 3); without a subject
  // MuJoCo would refuse them. The bound is far below anything physical.
  xml += "  <compiler angle=\"radian\" boundmass=\"1e-9\" boundinertia=\"1e-12\"/>\n";
  // Euler integration treats joint damping implicitly, which keeps stiff passive damping stable.
  xml += "  <option timestep=\"" + num(dt) + "\" gravity=\"" + vec3(model.gravity) + "\" integrator=\"Euler\">\n";
  xml += "    <flag contact=\"disable\"/>\n  </option>\n  <worldbody>\n";
  std::string indent = "    ";
  for (int i = 0; i < core::kDof; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const kinematics::Joint& joint = model.joints[k];
    const kinematics::DhRow& dh = joint.dh;
    // Frame i at q_i = 0: RotX(α) TransX(a) TransZ(d) RotZ(offset); the hinge then turns about z.
    const core::Vector3 pos(dh.a, -std::sin(dh.alpha) * dh.d, std::cos(dh.alpha) * dh.d);
    const Eigen::Quaterniond quat(Eigen::AngleAxisd(dh.alpha, core::Vector3::UnitX()) *
                                  Eigen::AngleAxisd(dh.theta_offset, core::Vector3::UnitZ()));
    xml += indent + "<body name=\"link" + std::to_string(i + 1) + "\" pos=\"" + vec3(pos) + "\" quat=\"" +
           num(quat.w()) + " " + num(quat.x()) + " " + num(quat.y()) + " " + num(quat.z()) + "\">\n";
    const double stiffness = config.human_passive ? subject.passive_stiffness[i] : 0.0;
    // With compliant drives their friction is on the motor side (sim/transmission.hpp).
    const double drive_viscous = config.transmission ? 0.0 : config.viscous[i];
    const double drive_coulomb = config.transmission ? 0.0 : config.coulomb[i];
    const double damping = drive_viscous + (config.human_passive ? subject.passive_damping[i] : 0.0);
    // With compliant drives the rotor's inertia is on the motor side of the spring
    // (sim/transmission.hpp), not on the link.
    const double armature = config.transmission ? 0.0 : joint.armature;
    xml += indent + "  <joint name=\"" + joint.name + "\" type=\"hinge\" axis=\"0 0 1\" armature=\"" +
           num(armature) + "\" damping=\"" + num(damping) + "\" frictionloss=\"" + num(drive_coulomb) +
           "\" stiffness=\"" + num(stiffness) + "\" springref=\"" + num(subject.passive_neutral[i]) +
           "\" limited=\"true\" range=\"" + num(joint.limits.lower - config.end_stop_margin) + " " +
           num(joint.limits.upper + config.end_stop_margin) + "\"/>\n";
    const core::Matrix3& I = joint.link.inertia;
    xml += indent + "  <inertial pos=\"" + vec3(joint.link.com) + "\" mass=\"" + num(joint.link.mass) +
           "\" fullinertia=\"" + num(I(0, 0)) + " " + num(I(1, 1)) + " " + num(I(2, 2)) + " " + num(I(0, 1)) + " " +
           num(I(0, 2)) + " " + num(I(1, 2)) + "\"/>\n";
    indent += "  ";
  }
  for (int i = core::kDof - 1; i >= 0; --i) {
    indent.resize(indent.size() - 2);
    xml += indent + "</body>\n";
  }
  xml += "  </worldbody>\n</mujoco>\n";
  return xml;
}

}  // namespace exoservo::sim
