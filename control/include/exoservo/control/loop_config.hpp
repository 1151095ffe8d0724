// The loop's part of the session file (config/sim/default.yaml documents it): the loop's rate and
// settling, what the controllers know of the arm (`nominal`), the supervisor's limits, the
// camera fusion's tolerances. The simulator's sections (plant, uncertainty, the simulated camera)
// are sim's (sim/simulation_config.hpp); the camera's files and placement are session's.
#pragma once

#include <cstdint>

#include "exoservo/adaptive/camera_fusion.hpp"
#include "exoservo/control/controller.hpp"
#include "exoservo/control/session_tick.hpp"
#include "exoservo/control/supervisor.hpp"

namespace exoservo::core {
class ConfigNode;
}

namespace exoservo::control {

/// What the controllers know of the arm (`nominal:`).
struct NominalSpec {
  bool diagonal_inertia = true;
  bool armature = false;  ///< whether the model knows the motors' reflected rotor inertia
  bool has_subject = true;
  double subject_height_m = 1.77;
  double subject_mass_kg = 81.0;
  Vector7 coulomb = Vector7::Zero();
  double coulomb_smoothing = core::deg_to_rad(1.0);
};

struct LoopConfig {
  double dt = 0.0005;
  double settle_s = 1.0;  ///< joint tasks: s after the reference ends
  double log_rate_hz = 500.0;
  double observer_bandwidth_hz = 0.0;  ///< loop.observer_bandwidth_hz (adaptive/joint_observer.hpp)
  NominalSpec nominal;
  SupervisorLimits supervisor;
  adaptive::FusionConfig fusion;
  double cartesian_settle_s = 1.0;  ///< s at x0 before a Cartesian path starts
};

/// The loop's sections of a session file's root: loop, nominal, supervisor, fusion, cartesian.
/// An unknown key or a value out of range is a ConfigError naming it.
LoopConfig parse_loop_config(const core::ConfigNode& root);

/// What the controllers know: the robot file's model, diagonal inertias if so configured, with
/// the average subject's arm, and the nominal Coulomb friction.
NominalModel make_nominal_model(const kinematics::RobotModel& robot, const NominalSpec& spec);

/// The tick's settings for a loop whose controllers know `nominal` of the robot file `robot`: the
/// joint observer adds the rotor inertia the nominal model leaves out and knows its Coulomb
/// friction.
SessionTickConfig session_tick_config(const LoopConfig& config, const kinematics::RobotModel& robot,
                                      const kinematics::RobotModel& nominal);

/// Every how many ticks log.csv takes a row (log_rate_hz of the loop's rate, at least every tick).
std::int64_t log_stride(const LoopConfig& config) noexcept;

}  // namespace exoservo::control
