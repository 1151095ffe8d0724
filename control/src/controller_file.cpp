#include "exoservo/control/controller_file.hpp"

#include "exoservo/control/adaptive_jacobian_controller.hpp"
#include "exoservo/control/joint_controllers.hpp"
#include "exoservo/core/config_node.hpp"
#include "exoservo/core/error.hpp"
#include "exoservo/kinematics/regressor.hpp"

namespace exoservo::control {
namespace {

using core::ConfigNode;

// Seven gains, each within [lo, hi].
Vector7 read_gains(const ConfigNode& gains, const char* key, double lo, double hi) {
  return gains.at(key).as_vector7_in(lo, hi);
}

constexpr double kMaxGain = 1e6;

const char* const kLaws = "unknown controller law (known: pid, ctc, smc, adaptive-tde, adaptive-jacobian)";

bool is_cartesian_law(const std::string& law) { return law == "adaptive-tde" || law == "adaptive-jacobian"; }

// γ̂'s box around the nominal kinematics: the lengths within a fraction, the tool offset within
// metres (the adaptation_bounds of both adaptive laws' files).
struct GammaBounds {
  double length_fraction = 0.3;
  double tool_m = 0.05;
};

GammaBounds read_gamma_bounds(const ConfigNode& root) {
  const ConfigNode b = root.at("adaptation_bounds");
  b.allow_only({"length_fraction", "tool_m"});
  return {b.at("length_fraction").as_double_in(0.0, 0.9), b.at("tool_m").as_double_in(0.0, 0.5)};
}

void set_gamma_bounds(const NominalModel& nominal, const GammaBounds& bounds, Vector5& lower, Vector5& upper) {
  const kinematics::Vector5 gamma0 = nominal.gamma_start();
  lower = gamma0;
  upper = gamma0;
  for (int i : {kinematics::kUpperArm, kinematics::kForearm}) {
    lower[i] *= 1.0 - bounds.length_fraction;
    upper[i] *= 1.0 + bounds.length_fraction;
  }
  for (int i : {kinematics::kToolX, kinematics::kToolY, kinematics::kToolZ}) {
    lower[i] -= bounds.tool_m;
    upper[i] += bounds.tool_m;
  }
}

}  // namespace

std::unique_ptr<JointController> parse_joint_controller(const ConfigNode& root, const NominalModel& nominal) {
  root.allow_only({"controller", "description", "source", "gains"});
  const ConfigNode kind = root.at("controller");
  const std::string law = kind.as_string();
  const ConfigNode gains = root.at("gains");
  if (law == "pid") {
    gains.allow_only({"kp", "ki", "kd"});
    PidGains g;
    g.kp = read_gains(gains, "kp", 0.0, kMaxGain);
    g.ki = read_gains(gains, "ki", 0.0, kMaxGain);
    g.kd = read_gains(gains, "kd", 0.0, kMaxGain);
    return std::make_unique<PidController>(g);
  }
  if (law == "ctc") {
    gains.allow_only({"kp", "kv", "ki"});
    CtcGains g;
    g.kp = read_gains(gains, "kp", 0.0, kMaxGain);
    g.kv = read_gains(gains, "kv", 0.0, kMaxGain);
    g.ki = read_gains(gains, "ki", 0.0, kMaxGain);
    return std::make_unique<ComputedTorqueController>(g, nominal);
  }
  if (law == "smc") {
    gains.allow_only({"lambda", "k", "phi"});
    SmcGains g;
    g.lambda = read_gains(gains, "lambda", 0.0, kMaxGain);
    g.k = read_gains(gains, "k", 0.0, kMaxGain);
    g.phi = read_gains(gains, "phi", 1e-6, 1e3);  // a zero layer would be the discontinuous sign
    return std::make_unique<SlidingModeController>(g, nominal);
  }
  if (is_cartesian_law(law)) {
    kind.fail(law + " is a Cartesian law: it runs Cartesian exercises only");
  }
  kind.fail(kLaws);
}

namespace {

// Whether a controller file holds a joint-space law (pid, ctc, smc) or a Cartesian one
// (adaptive-tde, adaptive-jacobian); ConfigError on an unknown law.
bool is_cartesian_controller(const std::string& path) {
  const ConfigNode root = ConfigNode::load_file(path);
  const ConfigNode kind = root.at("controller");
  const std::string law = kind.as_string();
  if (law == "pid" || law == "ctc" || law == "smc") {
    return false;
  }
  if (is_cartesian_law(law)) {
    return true;
  }
  kind.fail(kLaws);
}

}  // namespace

const char* default_controller(TaskSpace space) noexcept {
  return space == TaskSpace::kCartesian ? "adaptive-tde" : "ctc";
}

AdaptiveTdeFile load_adaptive_tde_file(const std::string& path) {
  const ConfigNode root = ConfigNode::load_file(path);
  root.allow_only({"controller", "name", "description", "source", "gains", "adaptation_bounds"});
  const ConfigNode kind = root.at("controller");
  if (kind.as_string() != "adaptive-tde") {
    kind.fail("expected an adaptive-tde controller");
  }
  AdaptiveTdeFile file;
  file.name = root.at("name").as_string();
  const ConfigNode g = root.at("gains");
  g.allow_only({"k1", "k2", "k3", "beta", "k4", "k4_forgetting_time_s", "k_f", "lambda", "tde_cutoff_hz",
                "null_space_gain", "armature_fraction", "tde_on_sent_torque", "k3_space"});
  AdaptiveTdeGains& gains = file.gains;
  gains.k1 = g.at("k1").as_double_in(1e-6, kMaxGain);
  gains.k2 = g.at("k2").as_double_in(1e-6, kMaxGain);
  gains.k3 = g.at("k3").as_double_in(0.0, kMaxGain);
  gains.beta = g.at("beta").as_double_in(1e-6, 1e4);
  gains.k4 = g.at("k4").as_double_in(0.0, 100.0);
  gains.k4_forgetting_time = g.at("k4_forgetting_time_s").as_double_in(0.0, 1000.0);
  const ConfigNode k_f = g.at("k_f");
  k_f.expect_size(5);
  for (int i = 0; i < 5; ++i) {
    gains.k_f[i] = k_f[static_cast<std::size_t>(i)].as_double_in(1e-9, kMaxGain);
  }
  gains.lambda = g.at("lambda").as_double_in(0.01, 1000.0);
  gains.tde_cutoff_hz = g.at("tde_cutoff_hz").as_double_in(0.1, 1000.0);
  gains.null_space_gain = g.at("null_space_gain").as_double_in(0.0, 1000.0);
  gains.armature_fraction = g.at("armature_fraction").as_double_in(0.0, 1.5);
  if (const auto sent = g.find("tde_on_sent_torque")) {
    gains.tde_on_sent_torque = sent->as_bool();
  }
  if (const auto space = g.find("k3_space")) {  // task (default) or joint: adaptive_tde_controller.hpp
    const std::string where = space->as_string();
    if (where != "task" && where != "joint") {
      space->fail("expected task or joint, got '" + where + "'");
    }
    gains.k3_joint_space = where == "joint";
  }
  const GammaBounds bounds = read_gamma_bounds(root);
  file.length_bound_fraction = bounds.length_fraction;
  file.tool_bound_m = bounds.tool_m;
  return file;
}

std::unique_ptr<JointController> load_joint_controller(const std::string& path, const NominalModel& nominal) {
  return parse_joint_controller(ConfigNode::load_file(path), nominal);
}

std::unique_ptr<Controller> load_controller(const std::string& path, const NominalModel& nominal,
                                            const TherapyTask& task, const kinematics::RobotModel& robot, double dt) {
  const bool cartesian = is_cartesian_controller(path);
  if (cartesian != task.is_cartesian()) {
    throw InputError("controller '" + path + "' is a " + (cartesian ? "Cartesian" : "joint-space") +
                     " law and exercise '" + task.name() + "' is a " + (cartesian ? "joint-space" : "Cartesian") +
                     " exercise: use " +
                     (cartesian ? "pid, ctc or smc" : "adaptive-tde, adaptive-tde-norec, adaptive-tde-fixed or adaptive-jacobian"));
  }
  if (!cartesian) {
    return load_joint_controller(path, nominal);
  }
  if (ConfigNode::load_file(path).at("controller").as_string() == "adaptive-jacobian") {
    return std::make_unique<AdaptiveJacobianController>(
        nominal, load_adaptive_jacobian_config(path, nominal, robot, task.cartesian_task(), task.rest(), dt));
  }
  const AdaptiveTdeFile file = load_adaptive_tde_file(path);
  return std::make_unique<AdaptiveTdeController>(
      nominal, adaptive_tde_config(file, nominal, robot, task.cartesian_task(), task.rest(), dt));
}

AdaptiveTdeConfig adaptive_tde_config(const AdaptiveTdeFile& file, const NominalModel& nominal,
                                      const kinematics::RobotModel& robot, CartesianTask task,
                                      const Vector7& q_posture, double dt) {
  AdaptiveTdeConfig c;
  c.name = file.name;
  c.gains = file.gains;
  c.task = task;
  set_gamma_bounds(nominal, {file.length_bound_fraction, file.tool_bound_m}, c.gamma_lower, c.gamma_upper);
  c.q_posture = q_posture;
  c.armature = kinematics::armature_of(robot);
  c.dt = dt;
  return c;
}

AdaptiveJacobianConfig load_adaptive_jacobian_config(const std::string& path, const NominalModel& nominal,
                                                    const kinematics::RobotModel& robot, CartesianTask task,
                                                    const Vector7& q_posture, double dt) {
  const ConfigNode root = ConfigNode::load_file(path);
  root.allow_only({"controller", "name", "description", "source", "gains", "adaptation_bounds"});
  AdaptiveJacobianConfig c;
  c.name = root.at("name").as_string();
  const ConfigNode g = root.at("gains");
  g.allow_only({"kp", "kv", "alpha", "ks", "null_space_gain", "kinematic_rate", "dynamic_rate"});
  AdaptiveJacobianGains& gains = c.gains;
  gains.kp = g.at("kp").as_double_in(1e-6, kMaxGain);
  gains.kv = g.at("kv").as_double_in(0.0, kMaxGain);
  gains.alpha = g.at("alpha").as_double_in(1e-6, 1e4);
  gains.ks = g.at("ks").as_double_in(1e-6, kMaxGain);
  gains.null_space_gain = g.at("null_space_gain").as_double_in(0.0, 1000.0);
  const ConfigNode k = g.at("kinematic_rate");
  k.expect_size(5);
  for (int i = 0; i < 5; ++i) {
    gains.kinematic_rate[i] = k[static_cast<std::size_t>(i)].as_double_in(0.0, kMaxGain);
  }
  const ConfigNode d = g.at("dynamic_rate");
  d.allow_only({"mass", "first_moment", "inertia", "rotor"});
  gains.mass_rate = d.at("mass").as_double_in(0.0, kMaxGain);
  gains.first_moment_rate = d.at("first_moment").as_double_in(0.0, kMaxGain);
  gains.inertia_rate = d.at("inertia").as_double_in(0.0, kMaxGain);
  gains.rotor_rate = d.at("rotor").as_double_in(0.0, kMaxGain);
  set_gamma_bounds(nominal, read_gamma_bounds(root), c.gamma_lower, c.gamma_upper);
  c.task = task;
  c.q_posture = q_posture;
  c.armature = kinematics::armature_of(robot);
  c.dt = dt;
  return c;
}

}  // namespace exoservo::control
