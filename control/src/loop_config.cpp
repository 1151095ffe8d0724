#include "exoservo/control/loop_config.hpp"

#include <algorithm>
#include <cmath>

#include "exoservo/core/config_node.hpp"
#include "exoservo/kinematics/anthropometrics.hpp"

namespace exoservo::control {
namespace {

using core::ConfigNode;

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
  spec.coulomb = node.at("coulomb_nm").as_vector7_in(0.0, 20.0);
  spec.coulomb_smoothing = core::deg_to_rad(node.at("coulomb_smoothing_deg_s").as_double_in(1e-3, 100.0));
  return spec;
}

}  // namespace

LoopConfig parse_loop_config(const ConfigNode& root) {
  LoopConfig c;
  const ConfigNode loop = root.at("loop");
  loop.allow_only({"rate_hz", "settle_s", "log_rate_hz", "observer_bandwidth_hz"});
  const double rate = loop.at("rate_hz").as_double_in(100.0, 20000.0);
  c.dt = 1.0 / rate;
  c.settle_s = loop.at("settle_s").as_double_in(0.0, 60.0);
  c.log_rate_hz = loop.at("log_rate_hz").as_double_in(1.0, rate);
  if (const auto observer = loop.find("observer_bandwidth_hz")) {  // optional: older recordings lack it
    c.observer_bandwidth_hz = observer->as_double_in(0.0, rate / (2.0 * core::kPi));
  }
  c.nominal = parse_nominal(root.at("nominal"));
  c.supervisor = parse_supervisor_limits(root.at("supervisor"));
  const ConfigNode fusion = root.at("fusion");
  fusion.allow_only({"max_age_s", "loss_timeout_s", "encoder_only_s"});
  c.fusion.max_age = fusion.at("max_age_s").as_double_in(0.01, 5.0);
  c.fusion.loss_timeout = fusion.at("loss_timeout_s").as_double_in(0.01, 10.0);
  c.fusion.encoder_only_time = fusion.at("encoder_only_s").as_double_in(0.0, 60.0);
  const ConfigNode cartesian = root.at("cartesian");
  cartesian.allow_only({"settle_s"});
  c.cartesian_settle_s = cartesian.at("settle_s").as_double_in(0.0, 30.0);
  return c;
}

SessionTickConfig session_tick_config(const LoopConfig& config, const kinematics::RobotModel& robot,
                                      const kinematics::RobotModel& nominal) {
  SessionTickConfig tick;
  tick.dt = config.dt;
  tick.settle_time = config.cartesian_settle_s;
  tick.settle_after = config.settle_s;
  tick.observer.bandwidth_hz = config.observer_bandwidth_hz;
  tick.observer.rotor_inertia = (kinematics::armature_of(robot) - kinematics::armature_of(nominal)).cwiseMax(0.0);
  tick.observer.coulomb = config.nominal.coulomb;
  tick.observer.coulomb_smoothing = config.nominal.coulomb_smoothing;
  return tick;
}

NominalModel make_nominal_model(const kinematics::RobotModel& robot, const NominalSpec& spec) {
  NominalModel nominal;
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

std::int64_t log_stride(const LoopConfig& config) noexcept {
  return std::max<std::int64_t>(1, std::lround(1.0 / (config.dt * config.log_rate_hz)));
}

}  // namespace exoservo::control
