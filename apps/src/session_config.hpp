// The session file (config/sim/default.yaml documents it): loop rate, plant differences, the
// controllers' nominal model and the supervisor's limits.
#pragma once

#include <optional>
#include <string>

#include "exoservo/calibration/calibration_file.hpp"
#include "exoservo/control/controller.hpp"
#include "exoservo/control/session_tick.hpp"
#include "exoservo/control/supervisor.hpp"
#include "exoservo/adaptive/camera_fusion.hpp"
#include "exoservo/sim/camera_rig.hpp"
#include "exoservo/sim/uncertainty.hpp"
#include "exoservo/sim/plant_config.hpp"

namespace exoservo::apps {

struct NominalSpec {
  bool diagonal_inertia = true;
  bool armature = false;  ///< whether the model knows the motors' reflected rotor inertia
  bool has_subject = true;
  double subject_height_m = 1.77;
  double subject_mass_kg = 81.0;
  core::Vector7 coulomb = core::Vector7::Zero();
  double coulomb_smoothing = core::deg_to_rad(1.0);
};

struct SessionConfig {
  std::string source;
  double dt = 0.0005;
  double settle_s = 1.0;
  double log_rate_hz = 500.0;
  double observer_bandwidth_hz = 0.0;   ///< loop.observer_bandwidth_hz (adaptive/joint_observer.hpp)
  sim::PlantConfig plant;
  NominalSpec nominal;
  control::SupervisorLimits supervisor;
  sim::CameraRigConfig camera;  ///< the true placement (the loop's calibration is drawn from `uncertainty`)
  std::string intrinsics_file;  ///< the files camera: named (a recording keeps copies)
  std::string bundle_file;
  std::string detector_file;
  std::string simulated_file;
  sim::KinematicUncertainty uncertainty;
  adaptive::FusionConfig fusion;
  double cartesian_settle_s = 1.0;
};

/// "rendered", "ideal" or "off"; throws InputError otherwise (naming the option).
sim::CameraMode parse_camera_mode(const std::string& option, const std::string& text);

SessionConfig load_session_config(const std::string& path);

/// The tick's settings from the session file, for a loop whose controllers know `nominal` of the
/// robot file `robot`: the joint observer adds the rotor inertia the nominal model leaves out and
/// knows its Coulomb friction.
control::SessionTickConfig session_tick_config(const SessionConfig& config, const kinematics::RobotModel& robot,
                                               const kinematics::RobotModel& nominal);

/// What the controllers know: the robot file's model, diagonal inertias if so configured, with
/// the average subject's arm, and the nominal Coulomb friction.
control::NominalModel make_nominal_model(const kinematics::RobotModel& robot, const NominalSpec& spec);

struct CalibratedNominal {
  control::NominalModel nominal;
  std::optional<calibration::CalibrationFile> calibration;  ///< the file's contents, when one was given
};

/// The nominal model with a calibration file's corrections applied (`path` "": none); a file for
/// another robot is refused (sim and run: --calibration).
CalibratedNominal calibrated_nominal(const kinematics::RobotModel& robot, const NominalSpec& spec,
                                     const std::string& path);

}  // namespace exoservo::apps
