#include "exoservo/sim/simulated_run.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <ctime>
#include <filesystem>
#include <limits>
#include <optional>

#include "exoservo/session/config_paths.hpp"
#include "exoservo/calibration/calibration_file.hpp"
#include "exoservo/control/cartesian_exercise.hpp"
#include "exoservo/control/controller_file.hpp"
#include "exoservo/control/exercise.hpp"
#include "exoservo/core/error.hpp"
#include "exoservo/kinematics/regressor.hpp"
#include "exoservo/kinematics/robot_file.hpp"
#include "exoservo/report/html_report.hpp"
#include "exoservo/report/output_files.hpp"
#include "exoservo/vision/camera_file.hpp"
#include "exoservo/sim/session.hpp"
#include "exoservo/session/recording.hpp"
#include "exoservo/session/run_description.hpp"
#include "exoservo/session/progress_bar.hpp"
#include "exoservo/session/session.hpp"
#include "exoservo/sim/simulation_config.hpp"

namespace exoservo::sim {

namespace {

// The calibration the loop used, as meta.yaml keeps it.
std::string calibration_yaml(const core::Isometry3& T_base_cam) {
  std::string s = "# the camera placement the loop believed (base frame), row-major 4x4\nT_base_cam: [";
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      s += fmt::format("{}{:.17g}", r + c == 0 ? "" : ", ", T_base_cam.matrix()(r, c));
    }
  }
  return s + "]\n";
}

void record_camera(const sim::SessionResult& result, report::RunInfo& info) {
  info.camera_frames = result.camera_frames;
  info.camera_detections = result.camera_detections;
  info.camera_latency_ms = result.camera_latency_ms;
  for (std::size_t i = 0; i < result.camera_status_counts.size(); ++i) {
    if (result.camera_status_counts[i] > 0) {
      info.camera_statuses.emplace_back(core::to_string(static_cast<core::MeasurementStatus>(i)),
                                        result.camera_status_counts[i]);
    }
  }
}

}  // namespace

namespace {

// What the run tells the report: session's description, with what only the simulator knows (the
// seed, the camera's figures, the plant's true parameters).
report::RunInfo run_info(const SimulationRequest& request, const sim::SessionSetup& setup, const sim::SessionResult& result) {
  report::RunInfo info = result.info;
  info.seed = request.seed;
  info.stopped = result.stopped || result.camera_lost;
  record_camera(result, info);
  info.mailbox_dropped = result.mailbox_dropped;
  if (info.cartesian) {
    const kinematics::Vector5 gamma_true = kinematics::kinematic_parameters(result.true_model);
    info.gamma_true.assign(gamma_true.data(), gamma_true.data() + 5);
    info.camera_scale = setup.uncertainty.camera_scale;
  }
  return info;
}

// The simulated session around a loaded one: the plant's subject, the simulator's sections of the
// session file, the camera rig on the session file's camera.
sim::SessionSetup simulated_setup(const SimulationRequest& request, session::LoadedSession& loaded,
                                  const sim::SimulationConfig& simulation, sim::CameraMode camera_mode) {
  sim::SessionSetup setup;
  setup.subject = sim::load_subject(loaded.files.subject);
  const bool cartesian = loaded.loop.task.is_cartesian();
  // The arm's and camera's uncertainty is what seed 001's adaptation handles: drawn for Cartesian
  // exercises and for calibration plans (which must see the arm as it really is); joint-space
  // therapy (seed 000) runs the arm and camera as the files give them.
  setup.uncertainty =
      cartesian || loaded.loop.task.calibration_plan() ? simulation.uncertainty : sim::KinematicUncertainty::none();
  setup.plant = simulation.plant;
  const session::CameraFiles& camera = loaded.file.camera;
  setup.camera.mode = camera_mode;
  if (cartesian && camera_mode == sim::CameraMode::kOff) {
    throw InputError("a Cartesian exercise needs the camera: --camera sim or ideal");
  }
  setup.camera.camera = camera.intrinsics;
  setup.camera.bundle = camera.bundle;
  setup.camera.simulated = simulation.simulated_camera;
  setup.camera.detector = camera.detector;
  setup.camera.T_base_cam = camera.T_base_cam;
  setup.camera.blackouts = simulation.blackouts;
  setup.camera.blackouts.insert(setup.camera.blackouts.end(), request.extra_blackouts.begin(),
                                request.extra_blackouts.end());
  setup.camera.faults = request.camera_faults;
  if (loaded.calibration) {
    setup.calibrated_T_base_cam = loaded.calibration->T_base_cam;
  }
  if (!loaded.lens_source.empty()) {
    setup.tracker_intrinsics = loaded.lens;
  }
  setup.seed = request.seed;
  setup.loop = std::move(loaded.loop);
  return setup;
}

}  // namespace

SimulationOutcome run_simulation(const SimulationRequest& request) {
  // Everything is read and validated before the output folder is touched.
  session::LoadedSession loaded = session::load_session(
      {request.exercise, request.controller, request.subject, request.robot, request.config, request.calibration,
       request.intrinsics});
  const sim::SimulationConfig simulation = sim::load_simulation_config(loaded.file.path);
  const sim::CameraMode camera_mode =
      request.camera.empty() ? simulation.camera_mode : sim::parse_camera_mode("--camera", request.camera);
  const std::string intrinsics_file =
      loaded.files.intrinsics.empty() ? loaded.file.camera.intrinsics_file : loaded.files.intrinsics;
  const control::LoopConfig config = loaded.file.loop;
  const std::optional<calibration::CalibrationFile> calibration = loaded.calibration;
  std::unique_ptr<control::Controller> controller = std::move(loaded.controller);
  const std::string controller_name = loaded.controller_name;
  if (!request.record_dir.empty()) {
    report::check_new_or_empty(request.record_dir, "--record");
    std::error_code ec;
    if (std::filesystem::weakly_canonical(request.record_dir, ec) == std::filesystem::weakly_canonical(request.out_dir, ec)) {
      throw InputError("--record " + request.record_dir + ": the same folder as --out (a dataset needs its own)");
    }
  }
  const sim::SessionSetup setup = simulated_setup(request, loaded, simulation, camera_mode);
  report::prepare_output_dir(request.out_dir);
  std::unique_ptr<session::Recording> recording;
  if (!request.record_dir.empty()) {
    session::RecordingSource source;
    source.files = loaded.files.by_role();
    source.files.emplace_back("bundle", loaded.file.camera.bundle_file);
    source.files.emplace_back("tracker", loaded.file.camera.detector_file);
    source.files.emplace_back("simulated_camera", simulation.simulated_camera_file);
    // The tracker's intrinsics: a replay tracks with the same (the file, or the calibration's lens).
    if (setup.tracker_intrinsics && request.intrinsics.empty()) {
      source.texts.emplace_back("intrinsics",
                                vision::camera_file_text(*setup.tracker_intrinsics, vision::CameraFileFormat::kOpenCv));
    } else {
      source.files.emplace_back("intrinsics", intrinsics_file);
    }
    // The calibration the loop used, whole: a replay applies the same corrections.
    source.calibration_yaml = calibration ? calibration::calibration_yaml(*calibration)
                                          : calibration_yaml(sim::nominal_calibration(setup));
    source.gamma_true = kinematics::kinematic_parameters(sim::true_model(setup));
    source.images = setup.camera.mode == sim::CameraMode::kRendered;
    source.seed = request.seed;
    source.camera = request.camera;
    recording = std::make_unique<session::Recording>(request.record_dir, source);
  }

  session::ProgressBar bar(fmt::format("{} · {} · {}", setup.loop.task.name(), controller_name, setup.subject.name),
                  request.show_progress);
  sim::SessionTaps taps;
  if (recording) {
    taps.recorder = recording->recorder();
    taps.truth = recording->truth_sink();
    taps.frames = recording->frame_sink();
  }
  taps.link = request.link;
  const sim::SessionResult result =
      sim::run_session(setup, std::move(controller), [&bar](double f) { bar.update(f); }, taps);
  bar.finish();

  SimulationOutcome out;
  out.request = request;
  out.out_dir = request.out_dir;
  out.info = run_info(request, setup, result);
  out.log_rows_dropped = result.log.dropped();
  if (recording) {
    out.info.recording = session::recording_counts(
        recording->close(), true, out.info.wall_seconds > 0 ? result.loop.end_time + config.dt : 0.0);
    out.info.recording_dir = request.record_dir;
  }
  const report::SessionView log(result.log.records(), result.truth);
  out.metrics = report::compute_metrics(log, out.info);
  out.moving_error_deg.resize(out.info.moving_joints.size());
  for (const report::Row s : log) {
    out.t.push_back(s.rec.t);
    for (std::size_t i = 0; i < out.info.moving_joints.size(); ++i) {
      const int j = out.info.moving_joints[i];
      out.moving_error_deg[i].push_back(core::rad_to_deg(s.rec.q_ref[j] - s.truth.q[j]));
    }
    const bool no_reference = out.info.cartesian && s.rec.phase == control::SessionPhase::kAcquiring;
    out.cartesian_error_mm.push_back(no_reference ? std::numeric_limits<double>::quiet_NaN()
                                                  : 1000.0 * (s.truth.x_ref - s.truth.x).norm());
  }
  session::write_run_files(request.out_dir, log, out.info, out.metrics, config,
                           report::metrics_json(out.metrics, out.info));
  return out;
}

}  // namespace exoservo::sim
