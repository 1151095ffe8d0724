#include "exoservo/control/cartesian_exercise.hpp"

#include <fmt/core.h>

#include "exoservo/control/exercise.hpp"
#include "exoservo/core/config_node.hpp"
#include "exoservo/core/error.hpp"
#include "exoservo/kinematics/jacobian.hpp"
#include "exoservo/kinematics/pseudo_inverse.hpp"

namespace exoservo::control {
namespace {

using core::ConfigNode;
using core::deg_to_rad;
using core::rad_to_deg;

}  // namespace

TaskSpace exercise_space(const std::string& path) {
  const ConfigNode root = ConfigNode::load_file(path);
  const ConfigNode space = root.at("space");
  const std::string text = space.as_string();
  if (text == "joint") {
    return TaskSpace::kJoint;
  }
  if (text == "cartesian") {
    return TaskSpace::kCartesian;
  }
  space.fail("expected joint or cartesian");
}

CartesianPath cartesian_path(const CartesianExercise& ex) {
  std::vector<PathPoint<3>> via;
  for (int r = 0; r < ex.repetitions; ++r) {
    for (const CartesianTarget& target : ex.targets) {
      via.push_back({target.offset, ex.dwell});
    }
  }
  via.push_back({core::Vector3::Zero(), 0.0});
  return CartesianPath(core::Vector3::Zero(), via, ex.max_speed, Profile::kQuintic, SpeedNorm::kEuclidean);
}

namespace {

// One damped least-squares step toward the target position (and, for the pose task, the start
// orientation), with the rest posture pulled in through the null space.
template <int M>
void reach_step(const kinematics::Frames& frames, const core::Vector3& target, const core::Matrix3& R_target,
                const Vector7& rest, Vector7& q) {
  const kinematics::DampingPolicy policy{1e-4, 0.02};
  Eigen::Matrix<double, M, 1> error;
  error.template head<3>() = target - frames.T_base_tool.translation();
  if constexpr (M == 6) {
    const Eigen::AngleAxisd rotation(R_target * frames.T_base_tool.linear().transpose());
    error.template tail<3>() = rotation.angle() * rotation.axis();
  }
  const Eigen::Matrix<double, M, core::kDof> J = kinematics::tool_jacobian(frames).topRows<M>();
  kinematics::PseudoInverse<M> pinv;
  kinematics::damped_pseudo_inverse<M>(J, policy, pinv);
  // N ν with N = I − J⁺J, as J⁺'s products with vectors (N itself, 7×7, is not formed).
  const Vector7 nu = 0.2 * (rest - q);
  q += pinv.J_pinv * Eigen::Matrix<double, M, 1>(error - J * nu) + nu;
}

}  // namespace

ReachabilityReport check_reachable(const CartesianExercise& ex, const kinematics::RobotModel& model) {
  ReachabilityReport report;
  const CartesianPath path = cartesian_path(ex);
  kinematics::Frames frames;
  kinematics::forward_kinematics(model, ex.rest, frames);
  const core::Vector3 start = frames.T_base_tool.translation();
  const core::Matrix3 R_start = frames.T_base_tool.linear();
  Vector7 q = ex.rest;
  const double margin = deg_to_rad(kExerciseMarginDeg);
  for (double t = 0.0; t <= path.duration() + 1e-9; t += 0.01) {
    const core::Vector3 target = start + path.sample(t).q;
    for (int iteration = 0; iteration < 5; ++iteration) {
      kinematics::forward_kinematics(model, q, frames);
      if (ex.task == CartesianTask::kPose) {
        reach_step<6>(frames, target, R_start, ex.rest, q);
      } else {
        reach_step<3>(frames, target, R_start, ex.rest, q);
      }
    }
    kinematics::forward_kinematics(model, q, frames);
    double error = (target - frames.T_base_tool.translation()).norm();
    if (ex.task == CartesianTask::kPose) {  // 1° of orientation counts as 2 mm (the tolerance below)
      const Eigen::AngleAxisd rotation(R_start * frames.T_base_tool.linear().transpose());
      error = std::max(error, 0.002 * rad_to_deg(rotation.angle()));
    }
    report.max_error = std::max(report.max_error, error);
    for (int j = 0; j < core::kDof && report.reachable; ++j) {
      const auto& l = model.joints[static_cast<std::size_t>(j)].limits;
      if (q[j] < l.lower + margin || q[j] > l.upper - margin) {
        report = {false, t, j, q[j], report.max_error, q};
      }
    }
    if (report.reachable && error > 0.002) {
      report = {false, t, -1, error, report.max_error, q};
    }
    if (!report.reachable) {
      return report;
    }
  }
  report.final_q = q;
  return report;
}

CartesianExercise load_cartesian_exercise(const std::string& path, const kinematics::RobotModel& model) {
  const ConfigNode root = ConfigNode::load_file(path);
  root.allow_only(
      {"name", "description", "space", "task", "rest_deg", "max_speed_m_s", "dwell_s", "repetitions", "targets"});
  CartesianExercise ex;
  ex.source = path;
  ex.name = root.at("name").as_string();
  if (const auto d = root.find("description")) {
    ex.description = d->as_string();
  }
  const ConfigNode space = root.at("space");
  if (space.as_string() != "cartesian") {
    space.fail("expected 'cartesian' here");
  }
  const ConfigNode task = root.at("task");
  if (task.as_string() == "position") {
    ex.task = CartesianTask::kPosition;
  } else if (task.as_string() == "pose") {
    ex.task = CartesianTask::kPose;
  } else {
    task.fail("task must be 'position' (3-D) or 'pose' (6-D)");
  }
  ex.rest = parse_posture_deg(root.at("rest_deg"), model);
  ex.max_speed = root.at("max_speed_m_s").as_double_in(0.01, 1.0);
  ex.dwell = root.at("dwell_s").as_double_in(0.0, 30.0);
  ex.repetitions = root.at("repetitions").as_int_in(1, 50);
  const ConfigNode targets = root.at("targets");
  if (targets.size() == 0) {
    targets.fail("an exercise needs at least one target");
  }
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const ConfigNode t = targets[i];
    t.allow_only({"name", "offset_m"});
    CartesianTarget target;
    target.name = t.at("name").as_string();
    const ConfigNode offset = t.at("offset_m");
    target.offset = offset.as_vector3();
    if (target.offset.norm() > 0.6) {
      offset.fail("a target more than 60 cm from the start is out of any arm's reach");
    }
    ex.targets.push_back(target);
  }
  const ReachabilityReport r = check_reachable(ex, model);
  if (!r.reachable) {
    const std::string what =
        r.joint >= 0
            ? fmt::format("joint {} ({}) reaches {:.1f}°, within {:g}° of its limit", r.joint + 1,
                          model.joints[static_cast<std::size_t>(r.joint)].name, rad_to_deg(r.value), kExerciseMarginDeg)
            : fmt::format("the hand stays {:.1f} mm from the path", r.value * 1000.0);
    targets.fail(fmt::format("not reachable from the rest posture: at t = {:.2f} s into the path {}", r.t, what));
  }
  return ex;
}

}  // namespace exoservo::control
