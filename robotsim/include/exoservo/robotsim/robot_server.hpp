// `exoservo robot-server`: the simulated ETS-MARSE and subject (the MuJoCo plant of `sim`) behind
// the driver protocol on the wall clock, standing in for the exoskeleton's real-time controller.
// Each 0.5 ms: take the controller's commands (robotlink::RobotEndpoint: one owner, arming, the
// watchdog), apply torque, hold or brake, step the plant, publish the encoders; with a camera
// stream, expose a frame of the true hand at the camera's rate (server_camera.hpp). The plant's
// truth never leaves the server but as an image, and with --truth into its own log (a dataset of
// one stream, truth/, on the server's clock), for scoring a run afterwards (`dataset add-truth`).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

namespace exoservo::robotsim {

struct ServerRequest {
  std::uint16_t port = 47000;
  std::string listen = "127.0.0.1";  ///< loopback unless the user names another address
  std::string subject = "s1";
  std::string robot = "ets-marse";
  std::string config;  ///< session file (its plant: and uncertainty: sections); empty: the shipped one
  std::uint64_t seed = 1;
  std::array<double, 7> start_deg{30, 20, 0, 90, 0, -5, 0};
  double watchdog_ms = 10.0;
  double duration_s = 0.0;  ///< 0: until SIGINT / SIGTERM
  /// Publish the rendered camera as MJPEG over HTTP on this port of `listen` (0: one the OS picks;
  /// the banner names the URL); unset: no camera.
  std::optional<std::uint16_t> camera_stream;
  /// Log the plant's true state every tick into this new dataset (producer robot-server); empty: none.
  std::string truth_dir;
  bool quiet = false;
};

/// Runs until stopped; prints events (controller connected, mode changes, watchdog brakes) on
/// stdout and a status line on stderr. Returns the exit code.
int run_robot_server(const ServerRequest& request);

}  // namespace exoservo::robotsim
