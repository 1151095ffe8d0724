// exoservo model [--robot FILE]: the loaded arm model as tables (DH, limits, masses).
#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include <memory>
#include <string>

#include "commands.hpp"
#include "exoservo/session/config_paths.hpp"
#include "exoservo/kinematics/robot_file.hpp"

namespace exoservo::apps {
namespace {

using core::rad_to_deg;
using kinematics::RobotModel;

void print_model(const RobotModel& model) {
  fmt::print("robot {} ({})\n\n", model.name, model.source);

  fmt::print("Modified DH (Craig): T(i-1,i) = RotX(alpha) TransX(a) RotZ(q + offset) TransZ(d)\n");
  fmt::print("{:>5}  {:<20} {:>10} {:>8} {:>8} {:>11}\n", "joint", "name", "alpha deg", "a m", "d m", "offset deg");
  for (int i = 0; i < kinematics::kDof; ++i) {
    const auto& j = model.joints[static_cast<std::size_t>(i)];
    fmt::print("{:>5}  {:<20} {:>10.1f} {:>8.4f} {:>8.4f} {:>11.1f}\n", i + 1, j.name, rad_to_deg(j.dh.alpha), j.dh.a,
               j.dh.d, rad_to_deg(j.dh.theta_offset));
  }

  fmt::print("\nLimits\n{:>5}  {:<40} {:>8} {:>8} {:>10} {:>9}\n", "joint", "motion", "min deg", "max deg", "max deg/s",
             "max N·m");
  for (int i = 0; i < kinematics::kDof; ++i) {
    const auto& j = model.joints[static_cast<std::size_t>(i)];
    fmt::print("{:>5}  {:<40} {:>8.1f} {:>8.1f} {:>10.1f} {:>9.2f}\n", i + 1, j.motion, rad_to_deg(j.limits.lower),
               rad_to_deg(j.limits.upper), rad_to_deg(j.limits.max_velocity), j.limits.max_torque);
  }

  fmt::print("\nLinks (centre of mass and inertia about it, in the link frame)\n");
  fmt::print("{:>5} {:>8}  {:>26}  {:>10} {:>10} {:>10} {:>10} {:>10} {:>10}\n", "link", "mass kg", "com m (x, y, z)",
             "Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz");
  double total = 0.0;
  for (int i = 0; i < kinematics::kDof; ++i) {
    const auto& b = model.joints[static_cast<std::size_t>(i)].link;
    total += b.mass;
    fmt::print(
        "{:>5} {:>8.3f}  ({:>7.4f}, {:>7.4f}, {:>7.4f})  {:>10.6f} {:>10.6f} {:>10.6f} {:>10.6f} {:>10.6f} {:>10.6f}\n",
        i + 1, b.mass, b.com.x(), b.com.y(), b.com.z(), b.inertia(0, 0), b.inertia(1, 1), b.inertia(2, 2),
        b.inertia(0, 1), b.inertia(0, 2), b.inertia(1, 2));
  }
  fmt::print("total mass {:.3f} kg (inertia unit kg·m²)\n", total);

  const auto& t = model.T_link7_tool.translation();
  fmt::print("\ntool in frame 7: translation ({:.4f}, {:.4f}, {:.4f}) m\n", t.x(), t.y(), t.z());
  fmt::print("gravity in frame 0: ({:.3f}, {:.3f}, {:.3f}) m/s²\n", model.gravity.x(), model.gravity.y(),
             model.gravity.z());
}

}  // namespace

Command add_model_command(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("model", "Print the loaded arm model: DH table, limits, masses");
  auto robot = std::make_shared<std::string>();
  sub->add_option("--robot", *robot, "Robot file, or the name of a shipped robot (default: ets-marse)");
  return {sub, [robot]() {
            const std::string path = session::resolve_config_file("robots", robot->empty() ? "ets-marse" : *robot);
            print_model(kinematics::load_robot_model(path));
            return kExitOk;
          }};
}

}  // namespace exoservo::apps
