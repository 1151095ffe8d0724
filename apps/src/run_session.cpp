#include "run_session.hpp"

#include <fmt/core.h>

#include <ctime>
#include <filesystem>

#include "config_paths.hpp"
#include "exoservo/control/controller_file.hpp"
#include "exoservo/control/exercise.hpp"
#include "exoservo/kinematics/robot_file.hpp"
#include "exoservo/report/html_report.hpp"
#include "exoservo/report/output_files.hpp"
#include "exoservo/sim/simulation.hpp"
#include "progress_bar.hpp"
#include "session_config.hpp"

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

RunOutcome run_session(const RunRequest& request) {
  // Everything is read and validated before the output folder is touched.
  const kinematics::RobotModel robot = kinematics::load_robot_model(resolve_config_file("robots", request.robot));
  SessionConfig config =
      load_session_config(request.config.empty() ? resolve_config_file("sim", "default") : request.config);
  if (!request.camera.empty()) {
    config.camera.mode = parse_camera_mode("--camera", request.camera);
  }
  const control::NominalModel nominal = make_nominal_model(robot, config.nominal);

  sim::SessionSetup setup;
  setup.robot = robot;
  setup.subject = sim::load_subject(resolve_config_file("subjects", request.subject));
  setup.exercise = control::load_exercise(resolve_config_file("exercises", request.exercise), robot);
  setup.plant = config.plant;
  setup.supervisor = config.supervisor;
  setup.nominal_model = nominal.model;
  setup.seed = request.seed;
  setup.dt = config.dt;
  setup.settle_time = config.settle_s;
  setup.camera = config.camera;
  setup.T_base_cam_nominal = config.T_base_cam_nominal;
  auto controller = control::load_controller(resolve_config_file("controllers", request.controller), nominal);
  const std::string controller_name = controller->name();
  report::prepare_output_dir(request.out_dir);

  ProgressBar bar(fmt::format("{} · {} · {}", setup.exercise.name, controller_name, setup.subject.name),
                  request.show_progress);
  const sim::SessionResult result =
      sim::run_joint_session(setup, std::move(controller), [&bar](double f) { bar.update(f); });
  bar.finish();

  RunOutcome out;
  out.out_dir = request.out_dir;
  report::RunInfo& info = out.info;
  info.controller = controller_name;
  info.exercise = setup.exercise.name;
  info.subject = setup.subject.name;
  info.seed = request.seed;
  info.dt = config.dt;
  for (const auto& joint : robot.joints) {
    info.joint_names.push_back(joint.name);
  }
  info.moving_joints = control::moving_joints(setup.exercise);
  info.stopped = result.stopped;
  for (const control::SafetyEvent& e : result.events) {
    info.events.push_back({e.t, control::to_string(e.kind), e.joint + 1, e.value, e.limit});
  }
  info.tick_us = result.tick_us;
  info.camera_frames = result.camera_frames;
  info.camera_detections = result.camera_detections;
  info.camera_latency_ms = result.camera_latency_ms;
  for (std::size_t i = 0; i < result.camera_status_counts.size(); ++i) {
    if (result.camera_status_counts[i] > 0) {
      info.camera_statuses.emplace_back(core::to_string(static_cast<core::MeasurementStatus>(i)),
                                        result.camera_status_counts[i]);
    }
  }
  info.measured_source = config.camera.mode == sim::CameraMode::kOff ? "encoders" : "camera";
  info.wall_seconds = result.wall_seconds;
  out.metrics = report::compute_metrics(result.log, info);
  out.moving_error_deg.resize(info.moving_joints.size());
  for (const core::TickSample& sample : result.log.samples()) {
    out.t.push_back(sample.t);
    for (std::size_t i = 0; i < info.moving_joints.size(); ++i) {
      const int j = info.moving_joints[i];
      out.moving_error_deg[i].push_back(core::rad_to_deg(sample.q_ref[j] - sample.q_true[j]));
    }
  }

  const int stride = std::max(1, static_cast<int>(std::lround(1.0 / (config.dt * config.log_rate_hz))));
  report::write_file_atomically(request.out_dir + "/log.csv", report::log_csv(result.log, stride));
  report::write_file_atomically(request.out_dir + "/report.html", report::html_report(result.log, info, out.metrics));
  report::write_file_atomically(request.out_dir + "/metrics.json", report::metrics_json(out.metrics, info));
  return out;
}

std::string summary_table(const RunOutcome& o) {
  const report::Metrics& m = o.metrics;
  std::string s = fmt::format("{} · {} · {} (seed {}) → {}\n", o.info.exercise, o.info.controller, o.info.subject,
                              o.info.seed, o.out_dir);
  s += fmt::format("  {:<24} {:>12} {:>14} {:>12}\n", "joint", "RMS err deg", "max |err| deg", "max |τ| N·m");
  for (int j : o.info.moving_joints) {
    s += fmt::format("  {:<24} {:>12.3f} {:>14.3f} {:>12.2f}\n",
                     fmt::format("{} {}", j + 1, o.info.joint_names[static_cast<std::size_t>(j)]), m.rms_error_deg[j],
                     m.max_abs_error_deg[j], m.torque_max_abs_nm[j]);
  }
  s += fmt::format("  tool error RMS {:.2f} mm (max {:.2f}); RMS ‖τ‖ {:.2f} N·m; chattering {:.4f} N·m/tick\n",
                   m.cartesian_rms_m * 1000, m.cartesian_max_m * 1000, m.torque_rms_norm_nm, m.chattering_nm);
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
                       e.value, e.limit, o.info.stopped ? " — exercise stopped" : "");
    }
  }
  return s;
}

}  // namespace exoservo::apps
