// exoservo exercises | controllers | subjects: what is shipped.
#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <filesystem>
#include <vector>

#include "commands.hpp"
#include "exoservo/session/config_paths.hpp"
#include "exoservo/control/cartesian_exercise.hpp"
#include "exoservo/control/exercise.hpp"
#include "exoservo/core/config_node.hpp"
#include "exoservo/kinematics/robot_file.hpp"
#include "exoservo/sim/subject.hpp"

namespace exoservo::apps {
namespace {

std::vector<std::string> shipped(const std::string& category) {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(session::config_dir() + "/" + category)) {
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") {
      files.push_back(entry.path().string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

int list_exercises() {
  const auto robot = kinematics::load_robot_model(session::resolve_config_file("robots", "ets-marse"));
  fmt::print("{:<30} {:>9} {:>5} {:>8}  {}\n", "exercise", "max speed", "reps", "length s", "what moves — description");
  for (const std::string& file : shipped("exercises")) {
    if (control::exercise_space(file) == control::TaskSpace::kCartesian) {
      const control::CartesianExercise ex = control::load_cartesian_exercise(file, robot);
      std::string targets;
      for (const control::CartesianTarget& t : ex.targets) {
        targets += (targets.empty() ? "" : ", ") + t.name;
      }
      fmt::print("{:<30} {:>5.2f} m/s {:>5} {:>8.1f}  hand {} through {} — {}\n", ex.name, ex.max_speed, ex.repetitions,
                 control::cartesian_path(ex).duration(),
                 ex.task == control::CartesianTask::kPosition ? "position (3-D)" : "pose (6-D)", targets,
                 ex.description);
      continue;
    }
    const control::Exercise ex = control::load_exercise(file, robot);
    std::string joints;
    for (int j : control::moving_joints(ex)) {
      joints += (joints.empty() ? "" : ", ") + robot.joints[static_cast<std::size_t>(j)].name;
    }
    fmt::print("{:<30} {:>5.0f} °/s {:>5} {:>8.1f}  {} — {}\n", ex.name, core::rad_to_deg(ex.max_speed), ex.repetitions,
               control::exercise_trajectory(ex).duration(), joints, ex.description);
  }
  return kExitOk;
}

int list_controllers() {
  fmt::print("{:<20} {:<13}  {}\n", "controller", "law", "description");
  for (const std::string& file : shipped("controllers")) {
    const core::ConfigNode root = core::ConfigNode::load_file(file);
    const std::string name = std::filesystem::path(file).stem().string();
    fmt::print("{:<20} {:<13}  {}\n", name, root.at("controller").as_string(),
               root.has("description") ? root.at("description").as_string() : "");
  }
  return kExitOk;
}

int list_subjects() {
  fmt::print("{:<12} {:>4} {:>7} {:>7} {:>10}  {}\n", "subject", "age", "height", "mass", "spasticity", "description");
  for (const std::string& file : shipped("subjects")) {
    const sim::Subject s = sim::load_subject(file);
    fmt::print("{:<12} {:>4} {:>5.2f} m {:>4.0f} kg {:>10}  {}\n", s.name, s.age_years, s.height_m, s.mass_kg,
               s.spasticity.enabled ? "elbow" : "none", s.description);
  }
  return kExitOk;
}

}  // namespace

Command add_exercises_command(CLI::App& app) {
  return {app.add_subcommand("exercises", "List the shipped exercises"), list_exercises};
}
Command add_controllers_command(CLI::App& app) {
  return {app.add_subcommand("controllers", "List the shipped controllers"), list_controllers};
}
Command add_subjects_command(CLI::App& app) {
  return {app.add_subcommand("subjects", "List the shipped subjects"), list_subjects};
}

}  // namespace exoservo::apps
