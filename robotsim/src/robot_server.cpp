#include "exoservo/robotsim/robot_server.hpp"

#include <fmt/core.h>

#include <cmath>
#include <unistd.h>

#include <cstdio>

#include "exoservo/session/config_paths.hpp"
#include "exoservo/core/clock.hpp"
#include "exoservo/core/error.hpp"
#include "exoservo/core/version.hpp"
#include "exoservo/datasets/writer.hpp"
#include "exoservo/kinematics/forward_kinematics.hpp"
#include "exoservo/kinematics/regressor.hpp"
#include "exoservo/kinematics/robot_file.hpp"
#include "exoservo/report/output_files.hpp"
#include "exoservo/robotlink/robot_endpoint.hpp"
#include "exoservo/robotlink/udp_socket.hpp"
#include "exoservo/sim/plant.hpp"
#include "exoservo/sim/uncertainty.hpp"
#include "exoservo/robotsim/robot_firmware.hpp"
#include "exoservo/robotsim/server_camera.hpp"
#include "exoservo/session/session_file.hpp"
#include "exoservo/sim/simulation_config.hpp"
#include "exoservo/core/stop_signals.hpp"

namespace exoservo::robotsim {
namespace {

// The server's truth log: a dataset of one stream (datasets/README.md, producer robot-server),
// written by the dataset writer's thread (the 2 kHz cycle only copies a row into its ring), on the
// server's clock. What it read is kept in its meta.yaml, as a recording keeps it.
class TruthLog {
 public:
  TruthLog(const std::string& dir, const ServerRequest& request, const std::vector<std::pair<std::string, std::string>>& files,
           const kinematics::RobotModel& true_model, const core::Isometry3& T_cam_base)
      : model_(true_model), T_cam_base_(T_cam_base) {
    datasets::DatasetMeta meta;
    meta.exoservo_version = core::version();
    meta.created_utc = datasets::utc_now();
    meta.producer = "robot-server";
    meta.seed = request.seed;
    for (const auto& [role, path] : files) {
      meta.files.emplace_back(role, datasets::file_copy(path));
    }
    datasets::WriterConfig config;
    config.loop = false;
    config.truth = true;
    writer_ = std::make_unique<datasets::DatasetWriter>(dir, std::move(meta), config);
    const kinematics::Vector5 gamma = kinematics::kinematic_parameters(true_model);
    for (int i = 0; i < 5; ++i) {
      row_.gamma[static_cast<std::size_t>(i)] = gamma[i];
    }
  }
  /// The true state the encoders read at robot time t. Real-time safe.
  void add(double t, const core::Vector7& q_true) noexcept {
    kinematics::forward_kinematics(model_, q_true, frames_);
    row_.t_ns = datasets::to_ns(t);
    row_.q = q_true;
    row_.T_cam_tool = T_cam_base_ * frames_.T_base_tool;
    writer_->truth(row_);
  }
  datasets::WriterStats close() {
    writer_->close();
    return writer_->stats();
  }
  const std::string& dir() const noexcept { return writer_->dir(); }

 private:
  const kinematics::RobotModel& model_;
  core::Isometry3 T_cam_base_;
  std::unique_ptr<datasets::DatasetWriter> writer_;
  kinematics::Frames frames_;
  datasets::TruthRow row_;
};

}  // namespace

int run_robot_server(const ServerRequest& request) {
  const std::string robot_path = session::resolve_config_file("robots", request.robot);
  const kinematics::RobotModel robot = kinematics::load_robot_model(robot_path);
  if (!request.truth_dir.empty()) {
    report::check_new_or_empty(request.truth_dir, "--truth");
  }
  const std::string session_path =
      request.config.empty() ? session::resolve_config_file("sim", "default") : request.config;
  const session::SessionFile config = session::load_session_file(session_path);
  const sim::SimulationConfig simulation = sim::load_simulation_config(session_path);
  const std::string subject_path = session::resolve_config_file("subjects", request.subject);
  const sim::Subject subject = sim::load_subject(subject_path);
  core::Vector7 q0;
  for (int j = 0; j < core::kDof; ++j) {
    q0[j] = core::deg_to_rad(request.start_deg[static_cast<std::size_t>(j)]);
    const auto& limits = robot.joints[static_cast<std::size_t>(j)].limits;
    if (!std::isfinite(q0[j]) || q0[j] < limits.lower || q0[j] > limits.upper) {
      throw InputError(fmt::format("--start-deg: joint {} at {}° is outside its workspace [{:.1f}°, {:.1f}°]", j + 1,
                                   request.start_deg[static_cast<std::size_t>(j)], core::rad_to_deg(limits.lower),
                                   core::rad_to_deg(limits.upper)));
    }
  }
  if (!std::isfinite(request.duration_s) || request.duration_s < 0.0) {
    throw InputError(fmt::format("--duration {}: expected a number of seconds ≥ 0", request.duration_s));
  }
  if (!(request.watchdog_ms > 0.0) || request.watchdog_ms > 1000.0) {
    throw InputError(fmt::format("--watchdog-ms {}: expected a time in (0, 1000] ms", request.watchdog_ms));
  }
  const robotlink::Endpoint listen = robotlink::parse_udp_url(
      "udp://" + request.listen + ":" + std::to_string(request.port), "--listen/--port");
  // A real robot differs from its files: the plant's dynamics and kinematics as `sim` draws them.
  const kinematics::RobotModel true_model = sim::perturb_kinematics(
      sim::make_true_model(robot, subject, simulation.plant, request.seed), simulation.uncertainty, request.seed);
  // The camera as it really is: where the shipped placement (what `run` believes without a
  // calibration) says, off by the calibration error `sim` draws, per seed.
  const core::Isometry3 T_base_cam_true = sim::miscalibrate(config.camera.T_base_cam, simulation.uncertainty, request.seed);
  const double dt = config.loop.dt;
  sim::SimulatedExoskeleton plant(true_model, simulation.plant, subject, dt, q0, request.seed);
  plant.set_brake(true, true);  // a robot powers up braked, and stays so until a hold arms it
  robotlink::UdpSocket socket(listen);
  std::unique_ptr<ServerCamera> camera;
  if (request.camera_stream) {
    // Its focal length off by the intrinsics' error, per seed, as `sim` draws it.
    ServerCameraConfig c;
    c.true_model = true_model;
    c.camera = config.camera.intrinsics;
    c.camera.fx *= 1.0 + simulation.uncertainty.camera_scale;
    c.camera.fy *= 1.0 + simulation.uncertainty.camera_scale;
    c.bundle = config.camera.bundle;
    c.simulated = simulation.simulated_camera;
    c.T_base_cam = T_base_cam_true;
    c.host = request.listen;
    c.port = *request.camera_stream;
    c.seed = request.seed;
    camera = std::make_unique<ServerCamera>(std::move(c));
  }
  // Last, once the socket and the camera have opened: a server that fails to start leaves no log.
  std::unique_ptr<TruthLog> truth;
  if (!request.truth_dir.empty()) {
    truth = std::make_unique<TruthLog>(request.truth_dir, request,
                                       std::vector<std::pair<std::string, std::string>>{
                                           {"robot", robot_path}, {"subject", subject_path}, {"session", config.path}},
                                       true_model, T_base_cam_true.inverse());
  }
  robotlink::RobotEndpoint endpoint(socket, {request.watchdog_ms / 1000.0, 1.0});
  const core::StopSignals signals;

  fmt::print("robot-server: the simulated {} with subject {} (seed {}) on udp://{} at {:.0f} Hz; watchdog {} ms; "
             "Ctrl-C to stop\n",
             robot.name, subject.name, request.seed, socket.local().to_string(), 1.0 / dt, request.watchdog_ms);
  if (camera) {
    fmt::print("robot-server: camera at {} ({:.0f} Hz, {}×{})\n", camera->url(), config.camera.intrinsics.rate_hz,
               config.camera.intrinsics.width, config.camera.intrinsics.height);
  }
  if (truth) {
    fmt::print("robot-server: the true state every tick → {} (on this server's clock; exoservo dataset add-truth "
               "puts it into a run's recording)\n",
               truth->dir());
  }
  std::fflush(stdout);

  core::SteadyClock clock;
  const bool terminal = isatty(STDERR_FILENO) != 0;
  RobotFirmware firmware(control::make_nominal_model(robot, config.loop.nominal).model, q0, simulation.plant.brake_engage_s);
  bool had_controller = false;
  std::size_t brakes_shown = 0;
  double worst_late = 0.0;
  double next_status = 0.5;
  core::RobotState state = plant.read();
  for (std::int64_t k = 0;; ++k) {
    const double deadline = static_cast<double>(k) * dt;
    clock.sleep_until(deadline);
    const double t = clock.now();
    const double late = t - deadline;
    worst_late = std::max(worst_late, late);
    if (core::StopSignals::requested() || (request.duration_s > 0.0 && t >= request.duration_s)) {
      break;
    }
    const robotlink::RobotCommand command = endpoint.poll(t);
    if (endpoint.has_controller() && !had_controller) {
      had_controller = true;
      fmt::print("t = {:.3f} s: controller {} took the robot\n", t, endpoint.controller().to_string());
      std::fflush(stdout);
    }
    if (endpoint.brake_count() > brakes_shown) {
      const robotlink::WatchdogBrake& b = endpoint.brake(brakes_shown++);
      fmt::print("t = {:.3f} s: watchdog: no valid command for {:.2f} ms (limit {} ms) → brakes engaged (this tick "
                 "{:.3f} ms late)\n",
                 b.t, b.silent_for * 1000.0, request.watchdog_ms, late * 1000.0);
      std::fflush(stdout);
    }
    plant.write(firmware.torque(command, state));
    plant.set_brake(firmware.brake_engaged());
    if (firmware.mode_changed()) {
      fmt::print("t = {:.3f} s: {}\n", t, robotlink::to_string(firmware.mode()));
      std::fflush(stdout);  // events are rare: flushed as they come, for whoever watches the log
    }
    plant.advance();
    state = plant.read();
    endpoint.publish(t, state.q, state.dq, plant.joint_torque());
    if (truth) {
      truth->add(t, plant.true_position());
    }
    if (camera) {
      camera->tick(t, plant.true_position());
    }
    if (!request.quiet && t >= next_status) {
      next_status += terminal ? 0.5 : 5.0;
      std::fprintf(stderr, "%srobot-server t %7.1f s · %-6s · commands %llu · late max %.3f ms%s", terminal ? "\r" : "", t,
                   robotlink::to_string(firmware.mode()), static_cast<unsigned long long>(endpoint.counters().commands),
                   worst_late * 1000.0, terminal ? "   " : "\n");
      worst_late = 0.0;
    }
  }
  const robotlink::EndpointCounters& c = endpoint.counters();
  if (!request.quiet && terminal) std::fprintf(stderr, "\n");
  fmt::print("robot-server: stopped; {} commands, {} corrupt, {} other version, {} from another address, {} out of "
             "order, {} refused unarmed, {} watchdog brakes\n",
             c.commands, c.corrupt, c.wrong_version, c.foreign, c.out_of_order, c.unarmed, c.watchdog_brakes);
  if (camera) {
    const ServerCameraCounts f = camera->counts();
    fmt::print("robot-server: camera: {} frames exposed, {} published, {} sent, {} skipped (render busy); render and "
               "encode at most {:.1f} ms\n",
               f.exposed, f.published, f.sent, f.skipped, f.render_ms_max);
  }
  if (truth) {
    const datasets::WriterStats w = truth->close();
    fmt::print("robot-server: truth: {} rows written to {}, {} dropped (writer behind), {:.1f} MB\n", w.truth,
               truth->dir(), w.truth_dropped, static_cast<double>(w.bytes) / 1e6);
  }
  return 0;
}

}  // namespace exoservo::robotsim
