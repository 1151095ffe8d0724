#include "run_session.hpp"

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
#include "progress_bar.hpp"
#include "exoservo/session/session.hpp"
#include "exoservo/sim/simulation_config.hpp"

namespace exoservo::apps {

std::string fresh_run_dir(const std::string& parent) {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
  std::string dir = parent + "/" + stamp;
  for (int n = 2; std::filesystem::exists(dir); ++n) {
    dir = parent + "/" + stamp + "-" + std::to_string(n);
  }
  return dir;
}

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
report::RunInfo run_info(const RunRequest& request, const sim::SessionSetup& setup, const sim::SessionResult& result) {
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
sim::SessionSetup simulated_setup(const RunRequest& request, session::LoadedSession& loaded,
                                  const sim::SimulationConfig& simulation, sim::CameraMode camera_mode) {
  sim::SessionSetup setup;
  setup.subject = sim::load_subject(session::resolve_config_file("subjects", request.subject));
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

RunOutcome run_session(const RunRequest& request) {
  // Everything is read and validated before the output folder is touched.
  session::LoadedSession loaded = session::load_session(
      {request.exercise, request.controller, request.subject, request.robot, request.config, request.calibration,
       request.intrinsics});
  const sim::SimulationConfig simulation = sim::load_simulation_config(loaded.file.path);
  const sim::CameraMode camera_mode =
      request.camera.empty() ? simulation.camera_mode : sim::parse_camera_mode("--camera", request.camera);
  const std::string intrinsics_file = request.intrinsics.empty()
                                          ? loaded.file.camera.intrinsics_file
                                          : session::resolve_config_file("cameras", request.intrinsics);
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
    source.files = loaded.files;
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

  ProgressBar bar(fmt::format("{} · {} · {}", setup.loop.task.name(), controller_name, setup.subject.name),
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

  RunOutcome out;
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

namespace {

// γ̂ against the plant's true kinematic parameters, and how the filtered prediction error fell.
std::string cartesian_summary(const report::Metrics& m, const report::RunInfo& info) {
  std::string s;
  if (m.gamma_hat_final.size() == 5 && info.gamma_true.size() == 5) {
    s += fmt::format("  {:<24} {:>10} {:>10} {:>10}\n", "kinematic parameter", "true mm", "γ̂ mm", "start mm");
    static const char* const kNames[] = {"upper arm d_e", "forearm d_w", "tool x", "tool y", "tool z"};
    for (std::size_t i = 0; i < 5; ++i) {
      s += fmt::format("  {:<24} {:>10.1f} {:>10.1f} {:>10.1f}\n", kNames[i], info.gamma_true[i] * 1000,
                       m.gamma_hat_final[i] * 1000, i < m.gamma_hat_start.size() ? m.gamma_hat_start[i] * 1000 : 0.0);
    }
  }
  if (info.task == "pose") {
    s += fmt::format("  true orientation error: RMS {:.2f}°, max {:.2f}°\n", m.orientation_rms_deg,
                     m.orientation_max_deg);
  }
  if (m.prediction_error_last_move > 0) {
    s += fmt::format(
        "  filtered prediction error ‖φγ̂ − z‖: first move {:.3g} mm/s, last {:.3g} mm/s ({:.0f}× smaller)\n",
        m.prediction_error_first_move * 1000, m.prediction_error_last_move * 1000,
        m.prediction_error_first_move / m.prediction_error_last_move);
  }
  return s;
}

}  // namespace

std::string summary_table(const RunOutcome& o) {
  const report::Metrics& m = o.metrics;
  std::string s = fmt::format("{} · {} · {} (seed {}) → {}\n", o.info.exercise, o.info.controller, o.info.subject,
                              o.info.seed, o.out_dir);
  if (o.info.cartesian) {
    s += cartesian_summary(m, o.info);
  } else {
    s += fmt::format("  {:<24} {:>12} {:>14} {:>12}\n", "joint", "RMS err deg", "max |err| deg", "max |τ| N·m");
    for (int j : o.info.moving_joints) {
      s += fmt::format("  {:<24} {:>12.3f} {:>14.3f} {:>12.2f}\n",
                       fmt::format("{} {}", j + 1, o.info.joint_names[static_cast<std::size_t>(j)]), m.rms_error_deg[j],
                       m.max_abs_error_deg[j], m.torque_max_abs_nm[j]);
    }
  }
  s += fmt::format(
      "  tool error RMS {:.2f} mm (max {:.2f}); RMS ‖τ‖ {:.2f} N·m; above 10 Hz {:.3f} N·m; chattering {:.4f} "
      "N·m/tick (command: {:.3f} N·m, {:.4f} N·m/tick)\n",
      m.cartesian_rms_m * 1000, m.cartesian_max_m * 1000, m.torque_rms_norm_nm, m.torque_high_frequency_rms_nm,
      m.chattering_nm, m.command_high_frequency_rms_nm, m.command_chattering_nm);
  if (o.info.cartesian) {
    s += fmt::format("  while the path runs ({:.1f} s): RMS {:.2f} mm in the camera frame, {:.2f} mm in the base frame\n",
                     m.tracking.seconds, m.tracking.rms_m * 1000, m.base_frame_tracking.rms_m * 1000);
  }
  if (o.info.camera_frames > 0) {
    s += fmt::format("  camera: {} frames, {} poses ({:.0f} %), tool error as measured RMS {:.2f} mm\n",
                     o.info.camera_frames, o.info.camera_detections,
                     100.0 * o.info.camera_detections / o.info.camera_frames, m.cartesian_rms_measured_m * 1000);
  }
  s += fmt::format("  {:.1f} s simulated in {:.2f} s ({:.0f}× real time); tick {:.2f} µs median, {:.2f} µs p99\n",
                   m.duration_s, o.info.wall_seconds, m.real_time_factor, m.tick_us_p50, m.tick_us_p99);
  if (o.info.events.empty()) {
    s += "  safety: no events\n";
  } else {
    for (const report::SafetyEventRecord& e : o.info.events) {
      s += fmt::format("  safety: {} at t = {:.3f} s, joint {}, value {:.4g}, limit {:.4g}{}\n", e.kind, e.t, e.joint,
                       e.value, e.limit, o.info.stopped && e.stops ? " — exercise stopped" : "");
    }
  }
  return s;
}

}  // namespace exoservo::apps
