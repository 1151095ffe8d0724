#include "exoservo/control/exercise.hpp"

#include <fmt/core.h>

#include <algorithm>

#include "exoservo/core/config_node.hpp"
#include "exoservo/core/error.hpp"

namespace exoservo::control {
namespace {

using core::ConfigNode;
using core::deg_to_rad;
using core::rad_to_deg;

int joint_index(const ConfigNode& key_node, const std::string& name, const kinematics::RobotModel& model) {
  for (int i = 0; i < core::kDof; ++i) {
    if (model.joints[static_cast<std::size_t>(i)].name == name) {
      return i;
    }
  }
  std::string known;
  for (const auto& j : model.joints) {
    known += (known.empty() ? "" : ", ") + j.name;
  }
  key_node.fail("unknown joint '" + name + "' (joints: " + known + ")");
}

// Rejects a posture outside the workspace shrunk by the exercise margin, naming joint and value.
void check_inside(const ConfigNode& node, int joint, double value_deg, const kinematics::RobotModel& model) {
  const auto& j = model.joints[static_cast<std::size_t>(joint)];
  const double lo = rad_to_deg(j.limits.lower) + kExerciseMarginDeg;
  const double hi = rad_to_deg(j.limits.upper) - kExerciseMarginDeg;
  if (value_deg < lo - 1e-9 || value_deg > hi + 1e-9) {
    node.fail(fmt::format("joint {} ({}) = {:g}° is outside the workspace [{:g}°, {:g}°] (Table 2 less a {:g}° margin)",
                          joint + 1, j.name, value_deg, lo, hi, kExerciseMarginDeg));
  }
}

}  // namespace

Vector7 parse_posture_deg(const ConfigNode& node, const kinematics::RobotModel& model) {
  node.expect_size(static_cast<std::size_t>(core::kDof));
  Vector7 q;
  for (int i = 0; i < core::kDof; ++i) {
    const ConfigNode item = node[static_cast<std::size_t>(i)];
    const double v = item.as_double();
    check_inside(item, i, v, model);
    q[i] = deg_to_rad(v);
  }
  return q;
}

Exercise parse_exercise(const ConfigNode& root, const kinematics::RobotModel& model) {
  root.allow_only({"name", "description", "space", "profile", "max_velocity_deg_s", "max_acceleration_deg_s2",
                   "repetitions", "dwell_s",
                   "rest_deg", "waypoints", "calibration"});
  Exercise ex;
  ex.source = root.file();
  ex.name = root.at("name").as_string();
  if (const auto c = root.find("calibration")) {
    ex.calibration = c->as_bool();
  }
  if (const auto d = root.find("description")) {
    ex.description = d->as_string();
  }
  const ConfigNode space = root.at("space");
  if (space.as_string() != "joint") {
    space.fail("only 'joint' exercises are supported here");
  }
  const ConfigNode profile = root.at("profile");
  const std::string p = profile.as_string();
  if (p == "cubic") {
    ex.profile = Profile::kCubic;
  } else if (p == "quintic") {
    ex.profile = Profile::kQuintic;
  } else {
    profile.fail("profile must be 'cubic' or 'quintic'");
  }
  ex.max_speed = deg_to_rad(root.at("max_velocity_deg_s").as_double_in(1.0, 180.0));
  if (const auto a = root.find("max_acceleration_deg_s2")) {
    if (ex.profile != Profile::kQuintic) {
      a->fail("max_acceleration_deg_s2 needs profile: quintic (its moves are rest to rest; the cubic spline's are not)");
    }
    ex.max_acceleration = deg_to_rad(a->as_double_in(1.0, 10000.0));
  }
  ex.repetitions = root.at("repetitions").as_int_in(1, 100);
  ex.dwell = root.has("dwell_s") ? root.at("dwell_s").as_double_in(0.0, 60.0) : 0.0;

  ex.rest = parse_posture_deg(root.at("rest_deg"), model);

  const ConfigNode waypoints = root.at("waypoints");
  if (waypoints.size() == 0) {
    waypoints.fail("an exercise needs at least one waypoint");
  }
  Vector7 posture = ex.rest;
  for (std::size_t w = 0; w < waypoints.size(); ++w) {
    const ConfigNode point = waypoints[w];
    for (const std::string& joint_name : point.keys()) {
      const ConfigNode value = point.at(joint_name);
      const int j = joint_index(value, joint_name, model);
      const double v = value.as_double();
      check_inside(value, j, v, model);
      posture[j] = deg_to_rad(v);
    }
    ex.waypoints.push_back(posture);
  }

  // The path between postures must stay inside too (a spline can overshoot a via point).
  const JointTrajectory trajectory = exercise_trajectory(ex);
  for (double t = 0.0; t <= trajectory.duration(); t += 0.005) {
    const Vector7 q = trajectory.sample(t).q;
    for (int j = 0; j < core::kDof; ++j) {
      const auto& limits = model.joints[static_cast<std::size_t>(j)].limits;
      const double margin = deg_to_rad(kExerciseMarginDeg) - 1e-9;
      if (q[j] < limits.lower + margin || q[j] > limits.upper - margin) {
        waypoints.fail(fmt::format(
            "the trajectory between the waypoints takes joint {} ({}) to {:.2f}° at t = {:.2f} s, "
            "outside the workspace less the {:g}° margin",
            j + 1, model.joints[static_cast<std::size_t>(j)].name, rad_to_deg(q[j]), t, kExerciseMarginDeg));
      }
    }
  }
  return ex;
}

Exercise load_exercise(const std::string& path, const kinematics::RobotModel& model) {
  return parse_exercise(core::ConfigNode::load_file(path), model);
}

JointTrajectory exercise_trajectory(const Exercise& exercise) {
  std::vector<ViaPoint> via;
  for (int r = 0; r < exercise.repetitions; ++r) {
    for (const Vector7& q : exercise.waypoints) {
      via.push_back({q, exercise.dwell});
    }
  }
  via.push_back({exercise.rest, 0.0});
  return JointTrajectory(exercise.rest, via, exercise.max_speed, exercise.profile, SpeedNorm::kMaxComponent,
                         exercise.max_acceleration);
}

std::vector<int> moving_joints(const Exercise& exercise) {
  std::vector<int> out;
  for (int j = 0; j < core::kDof; ++j) {
    const bool moves = std::any_of(exercise.waypoints.begin(), exercise.waypoints.end(),
                                   [&](const Vector7& q) { return std::abs(q[j] - exercise.rest[j]) > 1e-9; });
    if (moves) {
      out.push_back(j);
    }
  }
  return out;
}

}  // namespace exoservo::control
