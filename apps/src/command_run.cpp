// exoservo run: a live session against a robot over the driver protocol (docs/protocol.md).
#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include <memory>

#include "commands.hpp"
#include "exoservo/live/live_session.hpp"
#include "summary.hpp"

namespace exoservo::apps {

Command add_run_command(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("run", "Run a therapy session live, against a robot over UDP (docs/protocol.md)");
  auto request = std::make_shared<live::LiveRequest>();
  request->subject = "s1";
  auto quiet = std::make_shared<bool>(false);
  sub->add_option("--robot", request->robot_url, "The robot's controller: udp://HOST:PORT (e.g. udp://127.0.0.1:47000)")
      ->required();
  sub->add_option("--exercise", request->exercise, "Exercise name (exoservo exercises) or file, joint-space or Cartesian (which needs --camera)")
      ->required();
  sub->add_option("--controller", request->controller,
                  "Controller name (exoservo controllers) or file (default: adaptive-tde for a Cartesian exercise, "
                  "ctc for a joint one)");
  sub->add_option("--subject", request->subject, "Subject name (exoservo subjects) or file")->capture_default_str();
  sub->add_option("--model", request->robot, "Robot model name or file")->capture_default_str();
  sub->add_option("--config", request->config,
                  "Session file: loop rate, nominal model, supervisor (default: the shipped sim/default.yaml)");
  sub->add_option("--calibration", request->calibration,
                  "Calibration file (exoservo calibrate extrinsics): its corrections applied to the nominal model");
  sub->add_option("--camera", request->camera,
                  "Camera: http://HOST:PORT/PATH or rtsp://... (a stream), v4l2:/dev/videoN, kinect, a video file or a "
                  "folder of images; needed for Cartesian exercises (e.g. http://127.0.0.1:47001/camera.mjpg from "
                  "robot-server --camera-stream 47001)");
  sub->add_option("--intrinsics", request->intrinsics,
                  "The camera's intrinsics, name (config/cameras) or file (default: the calibration's, else the "
                  "session file's)");
  sub->add_option("--camera-latency-ms", request->camera_latency_ms,
                  "The camera's known capture-to-delivery delay, subtracted from each frame's arrival to stamp its "
                  "capture (a stream carries no capture time)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1000.0));
  sub->add_option("--record", request->record_dir, "Record the session as a dataset into this folder, new or empty");
  sub->add_option("--out", request->out_dir, "Output folder, new or empty (default: runs/<timestamp>)");
  sub->add_flag("--rt", request->realtime,
                "Real-time control thread: SCHED_FIFO, mlockall, pinned to the last CPU (a warning where refused)");
  sub->add_option("--connect-timeout", request->connect_timeout, "s to wait for the robot's first state")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 60.0));
  auto link_timeout_ms = std::make_shared<double>(10.0);
  sub->add_option("--link-timeout-ms", *link_timeout_ms,
                  "No new state for this long and the session stops (the controller's communication watchdog)")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 1000.0));
  sub->add_flag("--quiet", *quiet, "No status line");
  return {sub, [request, quiet, link_timeout_ms]() {
            live::LiveRequest r = *request;
            r.state_timeout = *link_timeout_ms / 1000.0;
            if (r.out_dir.empty()) {
              r.out_dir = fresh_run_dir("runs");
            }
            r.show_status = !*quiet;
            const live::LiveOutcome outcome = live::run_live(r);
            fmt::print("{}", live_summary(r, outcome));
            if (outcome.link_lost || outcome.robot_braked) {
              fmt::print(stderr, "exoservo: error: the robot at {} {}; files written to {}\n", r.robot_url,
                         outcome.link_lost ? "stopped answering (its watchdog brakes it)"
                                           : "was braked by its watchdog (it heard no command in time)",
                         r.out_dir);
              return kExitFailure;
            }
            return kExitOk;
          }};
}

}  // namespace exoservo::apps
