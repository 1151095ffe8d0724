#include "exoservo/live/live_session.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "exoservo/core/statistics.hpp"
#include "exoservo/session/config_paths.hpp"
#include "exoservo/session/recording.hpp"
#include "exoservo/session/run_description.hpp"
#include "exoservo/calibration/calibration_file.hpp"
#include "exoservo/control/base_frame_reference.hpp"
#include "exoservo/control/cartesian_exercise.hpp"
#include "exoservo/control/controller_file.hpp"
#include "exoservo/control/exercise.hpp"
#include "exoservo/control/session_loop.hpp"
#include "exoservo/core/error.hpp"
#include "exoservo/kinematics/forward_kinematics.hpp"
#include "exoservo/kinematics/robot_file.hpp"
#include "exoservo/kinematics/swivel_angle.hpp"
#include "exoservo/report/html_report.hpp"
#include "exoservo/report/output_files.hpp"
#include "exoservo/robotlink/udp_socket.hpp"
#include "exoservo/session/session.hpp"
#include "exoservo/vision/camera_file.hpp"
#include "exoservo/vision/frame_source.hpp"
#include "exoservo/robotlink/link_json.hpp"
#include "exoservo/live/live_camera.hpp"
#include "exoservo/live/live_pacer.hpp"
#include "realtime_setup.hpp"
#include "exoservo/core/stop_signals.hpp"

namespace exoservo::live {
namespace {

// How far the measured posture may be from the exercise's rest before the session starts: the
// first reference is the rest posture, and a law that starts far from it would jump.
constexpr double kStartTolerance = core::deg_to_rad(5.0);

void check_start(const core::RobotState& s, const control::TherapyTask& task, const kinematics::RobotModel& robot,
                 const std::string& url) {
  for (int j = 0; j < core::kDof; ++j) {
    const auto& joint = robot.joints[static_cast<std::size_t>(j)];
    if (s.q[j] < joint.limits.lower || s.q[j] > joint.limits.upper) {
      throw DriverError(fmt::format("robot {}: joint {} ({}) reads {:.1f}°, outside its workspace [{:.1f}°, {:.1f}°] "
                                    "in {}: no torque was sent",
                                    url, j + 1, joint.name, core::rad_to_deg(s.q[j]),
                                    core::rad_to_deg(joint.limits.lower), core::rad_to_deg(joint.limits.upper),
                                    robot.source.empty() ? robot.name : robot.source));
    }
    if (std::abs(s.q[j] - task.rest()[j]) > kStartTolerance) {
      throw DriverError(fmt::format(
          "robot {}: joint {} ({}) is at {:.1f}°, the exercise {} starts at {:.1f}° (more than {:.0f}° away): bring the "
          "arm to the exercise's rest posture first; no torque was sent",
          url, j + 1, joint.name, core::rad_to_deg(s.q[j]), task.name(), core::rad_to_deg(task.rest()[j]),
          core::rad_to_deg(kStartTolerance)));
    }
  }
}

// A live run has no truth: the report's "true" columns are what the encoders say, through the
// nominal model (RunInfo::scored_against says so in metrics.json and report.html); a Cartesian
// task's in the camera frame the loop believes (its calibration).
std::vector<core::TruthSample> encoder_truth(const std::vector<control::TickRecord>& records,
                                             const kinematics::RobotModel& model, bool cartesian,
                                             const core::Isometry3& T_cam_base) {
  std::vector<core::TruthSample> out;
  out.reserve(records.size());
  kinematics::Frames frames;
  // In the calibration the loop used both ways: the base-frame error is the camera-frame error
  // turned, with no calibration error to show.
  control::BaseFrameReference base_reference(T_cam_base.inverse(), T_cam_base.linear());
  for (const control::TickRecord& r : records) {
    core::TruthSample s;
    s.t = r.t;
    s.q = r.q;
    s.dq = r.dq;
    s.tau_joint = r.tau_sent;
    if (!cartesian) {
      kinematics::forward_kinematics(model, r.q_ref, frames);
      s.x_ref = frames.T_base_tool.translation();
    }
    kinematics::forward_kinematics(model, r.q, frames);
    s.x = frames.T_base_tool.translation();
    s.swivel_rad = kinematics::swivel_angle(frames, model.gravity);
    s.x_base = s.x;
    s.x_ref_base = s.x_ref;
    if (cartesian) {
      s.x_ref_base = base_reference(r);
      s.T_cam_tool = T_cam_base * frames.T_base_tool;
      s.x = s.T_cam_tool.translation();
      s.x_ref = r.x_ref;
      s.orientation_error_rad = Eigen::AngleAxisd(s.T_cam_tool.linear() * r.R_ref.transpose()).angle();
    }
    out.push_back(s);
  }
  return out;
}

double ms(double s) { return s * 1000.0; }

// The end of every session, on the control thread straight after its last tick: the brakes, sent
// once a tick for 5 ms (one datagram may be lost; the robot's watchdog stays the last resort).
void brake(robotlink::RobotClient& client, const core::SteadyClock& clock) noexcept {
  for (int i = 0; i < 10; ++i) {
    client.send_mode(robotlink::CommandMode::kBrake);
    clock.sleep_until(clock.now() + 0.0005);
  }
}

// Between the robot's first state and the loop's first tick (files created, --rt's mlockall,
// which can take longer than the robot's 10 ms watchdog): hold commands every millisecond, and the
// states read, so that the robot stays armed and the link fresh. Stopped before the loop uses the
// client (one thread at a time).
class KeepAlive {
 public:
  KeepAlive(robotlink::RobotClient& client, const core::SteadyClock& clock)
      : thread_([this, &client, &clock] {
          while (!stop_.load()) {
            client.send_mode(robotlink::CommandMode::kHold);
            client.drain();  // not a tick: no stale tick counted
            clock.sleep_until(clock.now() + 0.001);
          }
        }) {}
  ~KeepAlive() { stop(); }
  KeepAlive(const KeepAlive&) = delete;
  KeepAlive& operator=(const KeepAlive&) = delete;
  void stop() {
    stop_.store(true);
    if (thread_.joinable()) thread_.join();
  }

 private:
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// The status line, redrawn in place on a terminal (a line every 2 s otherwise), from the main
// thread while the loop runs.
class StatusLine {
 public:
  explicit StatusLine(bool enabled) : enabled_(enabled), terminal_(isatty(STDERR_FILENO) != 0) {}
  /// `frames`: the camera's frames so far (its rate is taken between two lines).
  void draw(LiveStatus& s, bool cartesian, std::uint64_t frames) {
    const double t = s.t.load();
    const double fps = t > last_t_ ? static_cast<double>(frames - last_frames_) / (t - last_t_) : 0.0;
    last_t_ = t;
    last_frames_ = frames;
    if (!enabled_ || (!terminal_ && ++calls_ % 8 != 0)) return;
    const double late = s.lateness_max.exchange(0.0);
    const std::string error =
        cartesian ? fmt::format("{:.2f} mm", s.error.load() * 1000.0) : fmt::format("{:.2f}°", core::rad_to_deg(s.error.load()));
    std::fprintf(stderr,
                 "%st %6.2f s · %-10s · %-8s · error %s · ‖τ‖ %6.2f N·m · camera %4.1f Hz · late max %.3f ms · stale %llu%s",
                 terminal_ ? "\r" : "", t, control::to_string(static_cast<control::SessionPhase>(s.phase.load())),
                 control::to_string(static_cast<control::SafetyState>(s.safety.load())), error.c_str(), s.torque.load(),
                 fps, late * 1000.0, static_cast<unsigned long long>(s.stale.load()), terminal_ ? "   " : "\n");
    std::fflush(stderr);
  }
  void finish() {
    if (enabled_ && terminal_) std::fprintf(stderr, "\n");
  }

 private:
  bool enabled_;
  bool terminal_;
  int calls_ = 0;
  double last_t_ = 0.0;
  std::uint64_t last_frames_ = 0;
};

// What a recording of the live session keeps: its files, and with the camera what a replay of
// the images needs (the tracker, its lens, the bundle); the calibration the loop used (the file
// whole, else the placement it believed).
session::RecordingSource recording_source(const LiveRequest& request, const session::LoadedSession& loaded,
                                          bool camera, const core::Isometry3& T_base_cam) {
  session::RecordingSource source;
  source.producer = "run";
  source.truth = false;
  source.files = loaded.files.by_role();
  if (camera) {
    source.files.emplace_back("bundle", loaded.file.camera.bundle_file);
    source.files.emplace_back("tracker", loaded.file.camera.detector_file);
    source.texts.emplace_back("intrinsics", vision::camera_file_text(loaded.lens, vision::CameraFileFormat::kOpenCv));
    source.images = true;
    source.camera = request.camera;
  }
  calibration::CalibrationFile placement;
  placement.T_base_cam = T_base_cam;
  source.calibration_yaml = calibration::calibration_yaml(loaded.calibration ? *loaded.calibration : placement);
  return source;
}

// metrics.json's `live` section (report/README.md): what ended the session, the ticks' lateness,
// the robot clock's offset, the real-time request, the camera's figures.
nlohmann::ordered_json live_section(const LiveRequest& request, const LiveLoopLog& figures,
                                    const control::SafetySupervisor& supervisor, bool robot_braked,
                                    std::size_t log_rows_dropped, const std::vector<std::string>& rt_warnings,
                                    const LiveCameraCounts* camera) {
  const bool have_offset = !figures.robot_clock_offset.empty();
  const double robot_clock_offset = have_offset ? core::percentile(figures.robot_clock_offset, 50) : 0.0;
  nlohmann::ordered_json live = {{"stop_cause", stop_cause(figures, supervisor, robot_braked)},
                                 {"tick_lateness_ms_p50", ms(core::percentile(figures.lateness, 50))},
                                 {"tick_lateness_ms_p99", ms(core::percentile(figures.lateness, 99))},
                                 {"tick_lateness_ms_p999", ms(core::percentile(figures.lateness, 99.9))},
                                 {"tick_lateness_ms_max", ms(core::percentile(figures.lateness, 100))},
                                 {"overruns", figures.overruns},
                                 {"robot_clock_offset_s", have_offset ? nlohmann::ordered_json(robot_clock_offset) : nullptr},
                                 {"log_rows_dropped", log_rows_dropped},
                                 {"realtime_requested", request.realtime},
                                 {"realtime_warnings", rt_warnings}};
  if (camera != nullptr) {
    const LiveCameraCounts& f = *camera;
    const double span = f.last_s - f.first_s;
    live["camera"] = {{"source", request.camera},
                      {"frames", f.frames},
                      {"rate_hz", f.frames > 1 && span > 0.0 ? static_cast<double>(f.frames - 1) / span : 0.0},
                      {"measured", f.measured},
                      {"detections", f.detections},
                      {"skipped", f.skipped},
                      {"before_start", f.before_start},
                      {"latency_compensation_ms", request.camera_latency_ms},
                      {"delay_ms_p50", core::percentile(f.delay_ms, 50)},
                      {"delay_ms_p99", core::percentile(f.delay_ms, 99)},
                      {"delay_ms_max", core::percentile(f.delay_ms, 100)},
                      {"ended", f.ended}};
  }
  return live;
}

}  // namespace

LiveOutcome run_live(const LiveRequest& request) {
  // Everything is read and checked before the robot is contacted, and the robot before any torque.
  const robotlink::Endpoint robot_address = robotlink::parse_udp_url(request.robot_url, "--robot");
  if (!std::isfinite(request.camera_latency_ms) || request.camera_latency_ms < 0.0 || request.camera_latency_ms > 1000.0) {
    throw InputError(fmt::format("--camera-latency-ms {}: expected a delay in [0, 1000] ms", request.camera_latency_ms));
  }
  session::LoadedSession loaded = session::load_session({request.exercise, request.controller, request.subject,
                                                         request.robot, request.config, request.calibration,
                                                         request.intrinsics});
  const control::LoopConfig& config = loaded.file.loop;
  const session::CameraFiles& camera_files = loaded.file.camera;
  const kinematics::RobotModel& robot = loaded.loop.robot;
  const control::NominalModel& nominal = loaded.loop.nominal;
  const control::TherapyTask& task = loaded.loop.task;
  const bool cartesian = task.is_cartesian();
  if (cartesian && request.camera.empty()) {
    throw InputError("--exercise " + request.exercise +
                     ": a Cartesian exercise needs the camera in the loop: --camera SOURCE (e.g. "
                     "http://127.0.0.1:47001/camera.mjpg from robot-server --camera-stream 47001)");
  }
  report::check_new_or_empty(request.out_dir, "--out");
  if (!request.record_dir.empty()) {
    report::check_new_or_empty(request.record_dir, "--record");
  }
  const core::Isometry3 T_base_cam = loaded.T_base_cam();
  const vision::CameraModel& lens = loaded.lens;

  // The session's own clock, zero at its first tick (a joint task's reference starts at its rest
  // posture, wherever the time spent connecting and preparing went); the camera stamps on it, so
  // it is declared before the camera, which outlives none of it.
  std::optional<core::SteadyClock> session_clock;
  // The camera before the robot: one that does not open, or gives another camera's frames, is
  // refused before the robot is contacted.
  core::MeasurementMailbox mailbox;
  std::unique_ptr<LiveCamera> camera;
  if (!request.camera.empty()) {
    camera = std::make_unique<LiveCamera>(
        vision::open_frame_source(request.camera, lens.rate_hz), request.camera,
        LiveCameraConfig{lens, camera_files.bundle, camera_files.detector, request.camera_latency_ms / 1000.0},
        mailbox);
  }

  // The robot: a remote one only by its explicit address; this side binds loopback for a local one.
  robotlink::UdpSocket socket({robot_address.is_loopback() ? robotlink::kLoopback : 0u, 0});
  core::SteadyClock clock;
  const std::int64_t stop_ticks = static_cast<std::int64_t>(std::ceil((config.supervisor.hold_time + 0.5) / config.dt));
  const std::int64_t max_ticks = session::max_ticks(loaded.loop) + stop_ticks;
  robotlink::RobotClient client(socket, robot_address, clock,
                                {request.state_timeout, static_cast<std::size_t>(max_ticks)});
  const core::RobotState first = client.connect(request.connect_timeout);
  KeepAlive keep_alive(client, clock);
  check_start(first, task, robot, request.robot_url);

  report::prepare_output_dir(request.out_dir);
  std::unique_ptr<session::Recording> recording;
  if (!request.record_dir.empty()) {
    recording = std::make_unique<session::Recording>(
        request.record_dir, recording_source(request, loaded, camera != nullptr, T_base_cam));
  }

  control::SessionTick tick = session::make_session_tick(loaded.loop, std::move(loaded.controller), T_base_cam);
  if (camera && recording) {
    camera->set_frame_sink(recording->frame_sink());
  }
  control::SessionLog log;
  log.reserve(static_cast<std::size_t>(max_ticks));
  control::TeeRecorder recorder(log, recording ? recording->recorder() : nullptr);
  LiveStatus status;
  const core::StopSignals signals;

  // The loop on its own thread (real-time attributes with --rt); the status line on this one.
  std::vector<std::string> rt_warnings;
  std::atomic<bool> done{false};
  std::exception_ptr failure;
  control::LoopStats stats;
  LiveLoopLog figures;
  std::thread control_thread([&] {
    try {
      if (request.realtime) {
        rt_warnings = make_thread_realtime();
        for (const std::string& w : rt_warnings) {  // before the first tick, not after the session
          fmt::print(stderr, "exoservo: warning: {}\n", w);
        }
      }
      keep_alive.stop();  // the loop's first tick follows at once
      const core::SteadyClock& now = session_clock.emplace();
      if (camera) {
        camera->begin(now);
      }
      LivePacer pacer(now, config.dt, 0.0, static_cast<double>(max_ticks - stop_ticks) * config.dt, client, tick,
                      core::StopSignals::flag(), status, static_cast<std::size_t>(max_ticks));
      stats = control::run_session_loop(tick, {now, client, mailbox, recorder, pacer}, max_ticks);
      figures = pacer.loop_log();
      brake(client, clock);
    } catch (...) {
      keep_alive.stop();  // one thread at a time on the client
      brake(client, clock);
      failure = std::current_exception();
    }
    done.store(true);
  });
  StatusLine line(request.show_status);
  while (!done.load()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
    line.draw(status, cartesian, camera ? camera->frames() : 0);
  }
  control_thread.join();
  line.finish();
  if (camera) {
    camera->stop();  // before the session's clock goes, and before the recording closes
  }
  if (failure) {
    std::rethrow_exception(failure);
  }

  report::RunInfo info = session::describe_run(loaded.loop, loaded.subject_name, tick, stats, camera != nullptr);
  info.live = true;
  info.scored_against = "the encoders through the nominal model (a live run has no truth)";
  info.moving_joints = task.moving_joints();  // a Cartesian task's too (all seven), as a live report has them
  figures.finished = figures.finished || session::path_finished(tick, stats);
  if (camera) {
    const LiveCameraCounts& f = camera->counts();
    info.camera_frames = static_cast<int>(f.frames);
    info.camera_detections = static_cast<int>(f.detections);
    info.camera_latency_ms = f.delay_ms;
    for (std::size_t i = 0; i < f.status_counts.size(); ++i) {
      if (f.status_counts[i] > 0) {
        info.camera_statuses.emplace_back(core::to_string(static_cast<core::MeasurementStatus>(i)), f.status_counts[i]);
      }
    }
  }
  info.mailbox_dropped = mailbox.dropped();
  const control::SafetySupervisor& supervisor = tick.supervisor();
  // The robot's clock on the loop's: the median over the ticks (each state's age at its tick, up
  // to a robot tick plus the latency, is the spread about it).
  const bool have_offset = !figures.robot_clock_offset.empty();
  const double robot_clock_offset = have_offset ? core::percentile(figures.robot_clock_offset, 50) : 0.0;
  if (recording) {
    const datasets::WriterStats w = recording->close(
        have_offset ? std::optional<std::int64_t>(datasets::to_ns(robot_clock_offset)) : std::nullopt);
    info.recording_dir = request.record_dir;
    info.recording = session::recording_counts(w, false, 0.0);
  }
  const std::vector<core::TruthSample> truth = encoder_truth(log.records(), nominal.model, cartesian, T_base_cam.inverse());
  const report::SessionView view(log.records(), truth);
  const report::Metrics metrics = report::compute_metrics(view, info);
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(report::metrics_json(metrics, info));
  j["link"] = nlohmann::ordered_json::parse(robotlink::link_json(client));
  const bool robot_braked = (client.last_state().faults & robotlink::fault::kWatchdog) != 0;
  j["live"] = live_section(request, figures, supervisor, robot_braked, log.dropped(), rt_warnings,
                           camera ? &camera->counts() : nullptr);
  session::write_run_files(request.out_dir, view, info, metrics, config, j.dump(2) + "\n");


  return {j.dump(2) + "\n", info, metrics, client.counters(), figures.overruns, figures.link_lost, robot_braked};
}

}  // namespace exoservo::live
