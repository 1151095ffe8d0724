#include "session_config.hpp"

#include "exoservo/core/config_node.hpp"
#include "exoservo/kinematics/anthropometrics.hpp"

namespace exoservo::apps {
namespace {

using core::ConfigNode;

core::Vector7 read_seven(const ConfigNode& node, double lo, double hi) {
  node.expect_size(static_cast<std::size_t>(core::kDof));
  core::Vector7 v;
  for (int i = 0; i < core::kDof; ++i) {
    v[i] = node[static_cast<std::size_t>(i)].as_double_in(lo, hi);
  }
  return v;
}

NominalSpec parse_nominal(const ConfigNode& node) {
  node.allow_only({"diagonal_inertia", "armature", "subject", "coulomb_nm", "coulomb_smoothing_deg_s"});
  NominalSpec spec;
  spec.diagonal_inertia = node.at("diagonal_inertia").as_bool();
  spec.armature = node.at("armature").as_bool();
  const ConfigNode subject = node.at("subject");
  if (subject.is_scalar() && subject.as_string() == "none") {
    spec.has_subject = false;
  } else {
    subject.allow_only({"height_m", "mass_kg"});
    spec.subject_height_m = subject.at("height_m").as_double_in(1.2, 2.2);
    spec.subject_mass_kg = subject.at("mass_kg").as_double_in(30.0, 200.0);
  }
  spec.coulomb = read_seven(node.at("coulomb_nm"), 0.0, 20.0);
  spec.coulomb_smoothing = core::deg_to_rad(node.at("coulomb_smoothing_deg_s").as_double_in(1e-3, 100.0));
  return spec;
}

}  // namespace

SessionConfig load_session_config(const std::string& path) {
  const ConfigNode root = ConfigNode::load_file(path);
  root.allow_only({"loop", "plant", "nominal", "supervisor"});
  SessionConfig c;
  c.source = path;
  const ConfigNode loop = root.at("loop");
  loop.allow_only({"rate_hz", "settle_s", "log_rate_hz"});
  const double rate = loop.at("rate_hz").as_double_in(100.0, 20000.0);
  c.dt = 1.0 / rate;
  c.settle_s = loop.at("settle_s").as_double_in(0.0, 60.0);
  c.log_rate_hz = loop.at("log_rate_hz").as_double_in(1.0, rate);
  c.plant = sim::parse_plant_config(root.at("plant"));
  c.nominal = parse_nominal(root.at("nominal"));
  c.supervisor = control::parse_supervisor_limits(root.at("supervisor"));
  return c;
}

control::NominalModel make_nominal_model(const kinematics::RobotModel& robot, const NominalSpec& spec) {
  control::NominalModel nominal;
  nominal.model = spec.diagonal_inertia ? kinematics::with_diagonal_inertias(robot) : robot;
  if (!spec.armature) {
    for (kinematics::Joint& joint : nominal.model.joints) {
      joint.armature = 0.0;
    }
  }
  if (spec.has_subject) {
    nominal.model = kinematics::with_subject_arm(nominal.model,
                                                 kinematics::arm_segments(spec.subject_height_m, spec.subject_mass_kg));
  }
  nominal.coulomb = spec.coulomb;
  nominal.coulomb_smoothing = spec.coulomb_smoothing;
  return nominal;
}

}  // namespace exoservo::apps
