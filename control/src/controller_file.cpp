#include "exoservo/control/controller_file.hpp"

#include "exoservo/control/joint_controllers.hpp"
#include "exoservo/core/config_node.hpp"
#include "exoservo/core/error.hpp"

namespace exoservo::control {
namespace {

using core::ConfigNode;

// Seven gains, each within [lo, hi].
Vector7 read_gains(const ConfigNode& gains, const char* key, double lo, double hi) {
  const ConfigNode node = gains.at(key);
  node.expect_size(static_cast<std::size_t>(core::kDof));
  Vector7 v;
  for (int i = 0; i < core::kDof; ++i) {
    v[i] = node[static_cast<std::size_t>(i)].as_double_in(lo, hi);
  }
  return v;
}

constexpr double kMaxGain = 1e6;

}  // namespace

std::unique_ptr<JointController> parse_controller(const ConfigNode& root, const NominalModel& nominal) {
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
  kind.fail("unknown controller law (known: pid, ctc, smc)");
}

std::unique_ptr<JointController> load_controller(const std::string& path, const NominalModel& nominal) {
  return parse_controller(ConfigNode::load_file(path), nominal);
}

}  // namespace exoservo::control
