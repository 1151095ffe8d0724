// A Cartesian session (seed 001): the simulated exoskeleton and subject, the simulated camera,
// the tag tracker, the camera/encoder fusion, an adaptive controller and the supervisor, closed on
// the virtual clock. On top of the plant–model differences of PlantConfig, the kinematics are
// uncertain the way the adaptation must handle (issue 5): the true upper-arm and forearm lengths
// and tool (tag) offset within ±10 % of nominal, the camera-to-base calibration off by a few mm
// and a degree or two, the camera's scale (focal length) slightly off.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "exoservo/adaptive/camera_fusion.hpp"
#include "exoservo/control/cartesian_controller.hpp"
#include "exoservo/control/cartesian_tick.hpp"
#include "exoservo/control/supervisor.hpp"
#include "exoservo/core/session_log.hpp"
#include "exoservo/sim/camera_rig.hpp"
#include "exoservo/sim/plant_config.hpp"
#include "exoservo/sim/simulation.hpp"
#include "exoservo/sim/subject.hpp"

namespace exoservo::core {
class ConfigNode;
}

namespace exoservo::sim {

struct KinematicUncertainty {
  double length_fraction = 0.10;     ///< true d_e, d_w within ± this of nominal (uniform, seeded)
  double tool_fraction = 0.10;       ///< true tool offset: each component ± this × its length
  double camera_rotation_deg = 1.5;  ///< calibration error, about a random axis
  double camera_translation_m = 0.005;
  double camera_scale = 0.02;  ///< true focal lengths are (1 + this) × the file's
};

/// Reads the `uncertainty:` section of a session file.
KinematicUncertainty parse_uncertainty(const core::ConfigNode& node);

struct CartesianSessionSetup {
  kinematics::RobotModel robot;
  Subject subject;
  PlantConfig plant;
  KinematicUncertainty uncertainty;
  control::SupervisorLimits supervisor;
  kinematics::RobotModel nominal_model;
  control::CartesianExercise exercise;
  CameraRigConfig camera;  ///< intrinsics and placement as the files say (the truth is derived)
  adaptive::FusionConfig fusion;
  control::CartesianTickConfig tick;
  std::uint64_t seed = 1;
  double dt = 0.0005;
};

struct CartesianSessionResult {
  core::SessionLog log;
  kinematics::RobotModel true_model;
  core::Isometry3 T_base_cam_true = core::Isometry3::Identity();
  core::Isometry3 T_base_cam_nominal = core::Isometry3::Identity();
  std::vector<control::SafetyEvent> events;
  std::vector<adaptive::FusionEvent> fusion_events;
  bool stopped = false;
  bool camera_lost = false;
  bool finished = false;
  double exercise_start = -1.0;
  std::vector<std::pair<double, double>> moves;  ///< the path's moves, loop time
  std::vector<double> tick_us;
  double wall_seconds = 0.0;
  int camera_frames = 0;
  int camera_detections = 0;
  std::array<int, 7> camera_status_counts{};
  std::vector<double> camera_latency_ms;
};

/// The true robot: make_true_model's, with d_e, d_w and the tool offset perturbed.
kinematics::RobotModel perturb_kinematics(const kinematics::RobotModel& model, const KinematicUncertainty& u,
                                          std::uint64_t seed);

/// What the loop believes the camera placement is: the truth off by the calibration error.
core::Isometry3 miscalibrate(const core::Isometry3& T_base_cam, const KinematicUncertainty& u, std::uint64_t seed);

CartesianSessionResult run_cartesian_session(const CartesianSessionSetup& setup,
                                             std::unique_ptr<control::CartesianController> controller,
                                             const core::Isometry3& T_base_cam_nominal, const Progress& progress = {});

}  // namespace exoservo::sim
