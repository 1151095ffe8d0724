// exoservo robot-server: the simulated exoskeleton behind the driver protocol, on the wall clock.
#include <CLI/CLI.hpp>

#include <memory>

#include "commands.hpp"
#include "exoservo/robotsim/robot_server.hpp"

namespace exoservo::apps {

Command add_robot_server_command(CLI::App& app) {
  CLI::App* sub = app.add_subcommand(
      "robot-server", "Serve the simulated exoskeleton and subject over UDP on the wall clock, as a robot's real-time "
                      "controller would (docs/protocol.md)");
  auto request = std::make_shared<robotsim::ServerRequest>();
  sub->add_option("--port", request->port, "UDP port")->capture_default_str()->check(CLI::Range(1, 65535));
  sub->add_option("--listen", request->listen,
                  "Address to listen on (default loopback only; name an interface's address to serve a network)")
      ->capture_default_str();
  sub->add_option("--subject", request->subject, "Subject name (exoservo subjects) or file")->capture_default_str();
  sub->add_option("--model", request->robot, "Robot model name or file")->capture_default_str();
  sub->add_option("--config", request->config, "Session file (its plant: and uncertainty: sections)");
  add_seed_option(*sub, request->seed, "Seed of the plant's perturbations and noise");
  sub->add_option("--start-deg", request->start_deg, "The arm's posture at start, 7 joint angles in degrees")
      ->capture_default_str()
      ->delimiter(',');
  sub->add_option("--watchdog-ms", request->watchdog_ms, "Brake after this long without a valid command")
      ->capture_default_str();
  sub->add_option("--duration", request->duration_s, "Stop after this many seconds (default: until Ctrl-C)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--camera-stream", request->camera_stream,
                  "Publish the rendered camera as MJPEG over HTTP on this port of --listen (0: any free port), "
                  "for run --camera http://HOST:PORT/camera.mjpg")
      ->check(CLI::Range(0, 65535));
  sub->add_option("--truth", request->truth_dir,
                  "Log the plant's true state every tick into this new dataset folder, for scoring a run's "
                  "recording afterwards (exoservo dataset add-truth RECORDING DIR)");
  sub->add_flag("--quiet", request->quiet, "No status line");
  return {sub, [request]() { return robotsim::run_robot_server(*request); }};
}

}  // namespace exoservo::apps
