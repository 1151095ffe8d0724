// A simulated session: the simulated exoskeleton and subject (plant.hpp), the simulated camera
// and tracker (camera_rig.hpp), stepped between ticks by a SimulatedWorld, around the one session
// loop (control/session_loop.hpp) on the virtual clock, as fast as the machine allows. Joint and
// Cartesian tasks alike; deterministic: the same inputs and seed give a bit-identical log.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <memory>
#include <vector>

#include "exoservo/adaptive/camera_fusion.hpp"
#include "exoservo/control/session_loop.hpp"
#include "exoservo/control/session_tick.hpp"
#include "exoservo/control/supervisor.hpp"
#include "exoservo/control/therapy_task.hpp"
#include "exoservo/core/truth_sample.hpp"
#include "exoservo/report/metrics.hpp"
#include "exoservo/session/session.hpp"
#include "exoservo/sim/camera_rig.hpp"
#include "exoservo/sim/plant_config.hpp"
#include "exoservo/sim/simulated_world.hpp"
#include "exoservo/sim/subject.hpp"
#include "exoservo/sim/uncertainty.hpp"

namespace exoservo::sim {

struct SessionSetup {
  /// What the loop is built from (session/session.hpp): the robot file, the nominal model, the
  /// task, the envelope, the limits, the fusion, the tick's settings (its dt the plant's step).
  session::LoopSetup loop;
  Subject subject;  ///< the plant's patient: body, passive joints, spasticity
  PlantConfig plant;
  /// The arm's and camera's differences from the files (none: KinematicUncertainty::none()).
  KinematicUncertainty uncertainty;
  CameraRigConfig camera;  ///< intrinsics and placement as the files say (the truth is derived); kOff: none
  /// The camera placement the loop believes when a calibration gives it (--calibration); unset:
  /// the truth off by the uncertainty's draw.
  std::optional<core::Isometry3> calibrated_T_base_cam;
  /// The intrinsics the loop's tracker uses when not the file's (a calibrated camera); the true
  /// camera stays the file's with the uncertainty's focal-length scale.
  std::optional<vision::CameraModel> tracker_intrinsics;
  std::uint64_t seed = 1;
};

struct SessionResult {
  /// The run as its report describes it (session/run_description.hpp); the rest of this result
  /// is what only the simulator adds, and the same facts as values for the tests.
  report::RunInfo info;
  control::SessionLog log;              ///< what the loop knew, every tick
  std::vector<core::TruthSample> truth; ///< what only the simulator knows, every tick (same index)
  kinematics::RobotModel true_model;
  core::Isometry3 T_base_cam_true = core::Isometry3::Identity();
  core::Isometry3 T_base_cam_nominal = core::Isometry3::Identity();  ///< the calibration the loop used
  std::vector<control::SafetyEvent> events;
  std::vector<adaptive::FusionEvent> fusion_events;
  bool stopped = false;      ///< the supervisor stopped the exercise
  bool camera_lost = false;  ///< the session ended holding a lost camera
  bool finished = false;     ///< a Cartesian path ran to its end
  double exercise_start = -1.0;
  std::vector<std::pair<double, double>> moves;  ///< the reference's moves, loop time
  control::LoopStats loop;
  int camera_frames = 0;      ///< frames exposed (dropped ones included)
  int camera_detections = 0;  ///< valid pose measurements
  std::array<int, 7> camera_status_counts{};  ///< index: core::MeasurementStatus
  std::vector<double> camera_latency_ms;
  std::uint64_t mailbox_dropped = 0;  ///< measurements lost to a full mailbox
};

/// What a recording taps from a session as it runs (each optional).
struct SessionTaps {
  control::Recorder* recorder = nullptr;                   ///< gets what the in-memory log gets
  std::function<void(const core::TruthSample&)> truth;     ///< each tick's truth
  std::function<void(const vision::Frame&)> frames;        ///< each rendered camera frame
  PlantLink* link = nullptr;  ///< between the loop and the plant (the fault matrix), else none
};

/// The calibration the loop believes for a setup: calibrated_T_base_cam, else the truth off by the
/// uncertainty's draw.
core::Isometry3 nominal_calibration(const SessionSetup& setup);

/// Runs `controller` (which must follow the task's space) on the setup.
SessionResult run_session(const SessionSetup& setup, std::unique_ptr<control::Controller> controller,
                          const control::Progress& progress = {}, const SessionTaps& taps = {});

/// The plant's true model for a setup (its dynamics from the subject and the seed, its kinematics
/// off by the uncertainty's draw): what run_session simulates.
kinematics::RobotModel true_model(const SessionSetup& setup);

}  // namespace exoservo::sim
