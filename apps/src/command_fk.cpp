// exoservo fk --q-deg q1,...,q7 [--robot FILE] [--json]: tool pose, Jacobian and gravity torque.
#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "commands.hpp"
#include "exoservo/session/config_paths.hpp"
#include "exoservo/core/error.hpp"
#include "exoservo/kinematics/dynamics.hpp"
#include "exoservo/kinematics/jacobian.hpp"
#include "exoservo/kinematics/robot_file.hpp"
#include "exoservo/core/number_list.hpp"

namespace exoservo::apps {
namespace {

using core::deg_to_rad;
using core::rad_to_deg;
using kinematics::kDof;
using kinematics::RobotModel;
using kinematics::Vector7;

struct FkOptions {
  std::string q_deg;
  std::string robot;
  bool json = false;
};

Vector7 parse_configuration(const RobotModel& model, const std::string& text) {
  const std::vector<double> values = core::parse_number_list("--q-deg", text);
  if (values.size() != static_cast<std::size_t>(kDof)) {
    throw InputError("--q-deg: expected " + std::to_string(kDof) + " joint angles in degrees, got " +
                     std::to_string(values.size()));
  }
  Vector7 q;
  for (int i = 0; i < kDof; ++i) {
    const auto& joint = model.joints[static_cast<std::size_t>(i)];
    const double lo = rad_to_deg(joint.limits.lower);
    const double hi = rad_to_deg(joint.limits.upper);
    const double v = values[static_cast<std::size_t>(i)];
    // Compare in degrees, as typed, so a limit value itself is accepted.
    if (v < lo - 1e-9 || v > hi + 1e-9) {
      throw InputError(fmt::format("--q-deg: joint {} ({}) = {}° is outside the workspace [{:g}°, {:g}°]", i + 1,
                                   joint.name, v, lo, hi));
    }
    q[i] = deg_to_rad(v);
  }
  return q;
}

template <typename Matrix>
nlohmann::json to_json(const Matrix& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) {
      row.push_back(m(r, c));
    }
    rows.push_back(row);
  }
  return rows;
}

int run_fk(const FkOptions& options) {
  const std::string path = session::resolve_config_file("robots", options.robot.empty() ? "ets-marse" : options.robot);
  const RobotModel model = kinematics::load_robot_model(path);
  const Vector7 q = parse_configuration(model, options.q_deg);

  kinematics::Frames frames;
  kinematics::forward_kinematics(model, q, frames);
  const kinematics::Matrix67 J = kinematics::tool_jacobian(frames);
  const Vector7 G = kinematics::gravity_torque(model, frames);
  const Eigen::Matrix4d T = frames.T_base_tool.matrix();

  if (options.json) {
    nlohmann::json out;
    out["T_base_tool"] = to_json(T);
    out["jacobian"] = to_json(J);
    out["gravity_torque"] = to_json(G.transpose())[0];
    fmt::print("{}\n", out.dump());
    return kExitOk;
  }
  fmt::print("robot {} ({})\nq (deg):", model.name, model.source);
  for (int i = 0; i < kDof; ++i) {
    fmt::print(" {:.3f}", rad_to_deg(q[i]));
  }
  const auto& p = frames.T_base_tool.translation();
  fmt::print("\n\nT_base_tool\n  position (m): {:10.6f} {:10.6f} {:10.6f}\n  rotation:\n", p.x(), p.y(), p.z());
  for (int r = 0; r < 3; ++r) {
    fmt::print("    {:10.6f} {:10.6f} {:10.6f}\n", T(r, 0), T(r, 1), T(r, 2));
  }
  fmt::print("\nJacobian (base frame; rows vx vy vz in m/rad, wx wy wz in rad/rad)\n");
  const char* row_names[] = {"vx", "vy", "vz", "wx", "wy", "wz"};
  for (int r = 0; r < 6; ++r) {
    fmt::print("  {}", row_names[r]);
    for (int c = 0; c < kDof; ++c) {
      fmt::print(" {:9.5f}", J(r, c));
    }
    fmt::print("\n");
  }
  fmt::print("\nGravity torque G(q) (N·m):");
  for (int i = 0; i < kDof; ++i) {
    fmt::print(" {:.4f}", G[i]);
  }
  fmt::print("\n");
  return kExitOk;
}

}  // namespace

Command add_fk_command(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("fk", "Forward kinematics: tool pose, Jacobian and gravity torque at q");
  auto options = std::make_shared<FkOptions>();
  sub->add_option("--q-deg", options->q_deg, "Joint angles q1,...,q7 in degrees")->required();
  sub->add_option("--robot", options->robot, "Robot file, or the name of a shipped robot (default: ets-marse)");
  sub->add_flag("--json", options->json, "Print one JSON object instead of tables");
  return {sub, [options]() { return run_fk(*options); }};
}

}  // namespace exoservo::apps
