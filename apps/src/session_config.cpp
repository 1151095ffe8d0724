#include "session_config.hpp"

#include "config_paths.hpp"
#include "exoservo/core/config_node.hpp"
#include "exoservo/core/error.hpp"
#include "exoservo/kinematics/anthropometrics.hpp"
#include "exoservo/vision/camera_file.hpp"

namespace exoservo::apps {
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

sim::CameraRigConfig parse_camera(const ConfigNode& node) {
  node.allow_only({"mode", "intrinsics", "bundle", "simulated", "detector", "position_m", "look_at_m", "image_up_m",
                   "blackouts_s"});
  sim::CameraRigConfig c;
  const ConfigNode mode = node.at("mode");
  try {
    c.mode = parse_camera_mode("camera.mode", mode.as_string());
  } catch (const InputError& e) {
    mode.fail("expected rendered, ideal or off");
  }
  c.camera = vision::load_camera(resolve_config_file("cameras", node.at("intrinsics").as_string()));
  c.bundle = vision::load_bundle(resolve_config_file("bundles", node.at("bundle").as_string()));
  const ConfigNode simulated = ConfigNode::load_file(resolve_config_file("vision", node.at("simulated").as_string()));
  simulated.allow_only({"simulated_camera"});
  c.simulated = vision::parse_simulated_camera_config(simulated.at("simulated_camera"));
  c.detector = vision::load_detector_config(resolve_config_file("vision", node.at("detector").as_string()));
  const ConfigNode position = node.at("position_m");
  try {
    c.T_base_cam =
        sim::look_at(position.as_vector3(), node.at("look_at_m").as_vector3(), node.at("image_up_m").as_vector3());
  } catch (const InputError& e) {
    position.fail(e.what());
  }
  if (const std::optional<ConfigNode> blackouts = node.find("blackouts_s")) {
    for (std::size_t i = 0; i < blackouts->size(); ++i) {
      const std::vector<double> w = (*blackouts)[i].as_doubles(2);
      if (!(w[0] >= 0.0 && w[1] > w[0])) {
        (*blackouts)[i].fail("expected [start, end] in seconds with 0 <= start < end");
      }
      c.blackouts.emplace_back(w[0], w[1]);
    }
  }
  return c;
}

}  // namespace

sim::CameraMode parse_camera_mode(const std::string& option, const std::string& text) {
  if (text == "rendered" || text == "sim") {
    return sim::CameraMode::kRendered;
  }
  if (text == "ideal") {
    return sim::CameraMode::kIdeal;
  }
  if (text == "off") {
    return sim::CameraMode::kOff;
  }
  throw InputError(option + ": expected sim (rendered), ideal or off, got '" + text + "'");
}

SessionConfig load_session_config(const std::string& path) {
  const ConfigNode root = ConfigNode::load_file(path);
  root.allow_only({"loop", "plant", "nominal", "supervisor", "camera", "uncertainty", "fusion", "cartesian"});
  SessionConfig c;
  c.source = path;
  const ConfigNode loop = root.at("loop");
  loop.allow_only({"rate_hz", "settle_s", "log_rate_hz", "observer_bandwidth_hz"});
  const double rate = loop.at("rate_hz").as_double_in(100.0, 20000.0);
  c.dt = 1.0 / rate;
  c.settle_s = loop.at("settle_s").as_double_in(0.0, 60.0);
  c.log_rate_hz = loop.at("log_rate_hz").as_double_in(1.0, rate);
  if (const auto observer = loop.find("observer_bandwidth_hz")) {  // optional: older recordings lack it
    c.observer_bandwidth_hz = observer->as_double_in(0.0, rate / (2.0 * core::kPi));
  }
  c.plant = sim::parse_plant_config(root.at("plant"));
  c.nominal = parse_nominal(root.at("nominal"));
  c.supervisor = control::parse_supervisor_limits(root.at("supervisor"));
  c.camera = parse_camera(root.at("camera"));
  c.intrinsics_file = resolve_config_file("cameras", root.at("camera").at("intrinsics").as_string());
  c.bundle_file = resolve_config_file("bundles", root.at("camera").at("bundle").as_string());
  c.detector_file = resolve_config_file("vision", root.at("camera").at("detector").as_string());
  c.simulated_file = resolve_config_file("vision", root.at("camera").at("simulated").as_string());
  c.uncertainty = sim::parse_uncertainty(root.at("uncertainty"));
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

control::SessionTickConfig session_tick_config(const SessionConfig& config, const kinematics::RobotModel& robot,
                                               const kinematics::RobotModel& nominal) {
  control::SessionTickConfig tick;
  tick.dt = config.dt;
  tick.settle_time = config.cartesian_settle_s;
  tick.settle_after = config.settle_s;
  tick.observer.bandwidth_hz = config.observer_bandwidth_hz;
  tick.observer.rotor_inertia = (kinematics::armature_of(robot) - kinematics::armature_of(nominal)).cwiseMax(0.0);
  tick.observer.coulomb = config.nominal.coulomb;
  tick.observer.coulomb_smoothing = config.nominal.coulomb_smoothing;
  return tick;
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

CalibratedNominal calibrated_nominal(const kinematics::RobotModel& robot, const NominalSpec& spec,
                                     const std::string& path) {
  CalibratedNominal out{make_nominal_model(robot, spec), std::nullopt};
  if (!path.empty()) {
    out.calibration = calibration::load_calibration_file(path);
    calibration::check_robot(*out.calibration, robot, path);
    out.nominal.model = calibration::apply_corrections(out.nominal.model, *out.calibration);
  }
  return out;
}

}  // namespace exoservo::apps
