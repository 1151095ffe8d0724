// Controller files (config/controllers/<name>.yaml): which law and its gains.
#pragma once

#include <memory>
#include <string>

#include "exoservo/control/adaptive_jacobian_controller.hpp"
#include "exoservo/control/adaptive_tde_controller.hpp"
#include "exoservo/control/controller.hpp"
#include "exoservo/control/joint_controllers.hpp"
#include "exoservo/control/therapy_task.hpp"

namespace exoservo::core {
class ConfigNode;
}

namespace exoservo::control {

/// Builds the law a controller file describes for a task: pid, ctc and smc for joint tasks,
/// adaptive-tde and adaptive-jacobian for Cartesian ones (its bounds, posture and task from the task, its rotor inertia
/// from `robot`, the robot file's model). Gains are range-checked; an unknown key, a missing gain
/// or a negative value is a ConfigError naming the file, key and value; a law for the other kind
/// of task is an InputError that names the laws that fit.
std::unique_ptr<Controller> load_controller(const std::string& path, const NominalModel& nominal,
                                            const TherapyTask& task, const kinematics::RobotModel& robot, double dt);

/// A joint-space law (pid, ctc, smc) from its file (what load_controller builds for joint tasks).
std::unique_ptr<JointController> load_joint_controller(const std::string& path, const NominalModel& nominal);
std::unique_ptr<JointController> parse_joint_controller(const core::ConfigNode& root, const NominalModel& nominal);

/// The shipped law a session runs when none is named: adaptive-tde for a Cartesian task (seed
/// 001), ctc for a joint one (seed 000's computed torque with its integral term).
const char* default_controller(TaskSpace space) noexcept;

/// An adaptive-tde controller file: its name, gains and the adaptation bounds (fractions of the
/// nominal lengths, metres around the nominal tool offset).
struct AdaptiveTdeFile {
  std::string name;
  AdaptiveTdeGains gains;
  double length_bound_fraction = 0.3;
  double tool_bound_m = 0.05;
};
AdaptiveTdeFile load_adaptive_tde_file(const std::string& path);

/// The controller's configuration for a task: the file's gains, γ̂'s bounds around the nominal
/// kinematics, the task (position or pose) and its rest posture (the null-space target), the robot
/// file's rotor inertia.
AdaptiveTdeConfig adaptive_tde_config(const AdaptiveTdeFile& file, const NominalModel& nominal,
                                      const kinematics::RobotModel& robot, CartesianTask task,
                                      const Vector7& q_posture, double dt);

/// An adaptive-jacobian controller file (config/controllers/adaptive-jacobian.yaml) as the law's
/// configuration for a task: its gains, γ̂'s bounds, the task and its rest posture, the robot
/// file's rotor inertia as θ̂_d's start.
AdaptiveJacobianConfig load_adaptive_jacobian_config(const std::string& path, const NominalModel& nominal,
                                                    const kinematics::RobotModel& robot, CartesianTask task,
                                                    const Vector7& q_posture, double dt);

}  // namespace exoservo::control
