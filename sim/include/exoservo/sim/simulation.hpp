// A joint-space therapy session closed around the simulated exoskeleton, on the virtual clock at
// the control rate, as fast as the machine allows. Deterministic: the same inputs and seed give a
// bit-identical log.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "exoservo/control/controller.hpp"
#include "exoservo/control/exercise.hpp"
#include "exoservo/control/supervisor.hpp"
#include "exoservo/core/session_log.hpp"
#include "exoservo/sim/camera_rig.hpp"
#include "exoservo/sim/plant_config.hpp"
#include "exoservo/sim/subject.hpp"

namespace exoservo::sim {

struct SessionSetup {
  kinematics::RobotModel robot;  ///< as the robot file describes it
  Subject subject;
  PlantConfig plant;
  control::SupervisorLimits supervisor;
  kinematics::RobotModel nominal_model;  ///< what the loop knows: the supervisor holds with it, x_measured uses it
  control::Exercise exercise;
  std::uint64_t seed = 1;
  double dt = 0.0005;        ///< 2 kHz (Rahman et al. §IV: torque updated every 0.5 ms)
  double settle_time = 1.0;  ///< s simulated after the reference ends
  CameraRigConfig camera;    ///< mode kOff: no camera
  /// Where the loop believes the camera is (the calibration); the rig's T_base_cam is the truth.
  core::Isometry3 T_base_cam_nominal = core::Isometry3::Identity();
};

struct SessionResult {
  core::SessionLog log;
  kinematics::RobotModel true_model;
  std::vector<control::SafetyEvent> events;
  bool stopped = false;
  std::vector<double> tick_us;  ///< wall time of each tick's controller and supervisor, µs
  double wall_seconds = 0.0;    ///< whole loop, plant included
  int camera_frames = 0;        ///< frames exposed (dropped ones included)
  int camera_detections = 0;    ///< valid pose measurements
  std::vector<double> camera_latency_ms;
  std::array<int, 7> camera_status_counts{};  ///< index: core::MeasurementStatus
};

/// Called now and then with the fraction done (0..1).
using Progress = std::function<void(double)>;

SessionResult run_joint_session(const SessionSetup& setup, std::unique_ptr<control::JointController> controller,
                                const Progress& progress = {});

}  // namespace exoservo::sim
