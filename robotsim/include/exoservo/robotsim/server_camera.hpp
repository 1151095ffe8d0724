// robot-server's camera: the rendered camera of `sim` (vision::SimulatedCamera) looking at the
// plant's true hand, published as MJPEG over HTTP (mjpeg_stream.hpp). The robot's 2 kHz cycle only
// hands over the true joint positions when a frame is due; rendering and JPEG encoding run on a
// thread of their own, so the cycle never waits for an image. The truth stays in this process:
// what leaves it is the image, as from a real camera.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "exoservo/core/types.hpp"
#include "exoservo/kinematics/robot_model.hpp"
#include "exoservo/vision/simulated_camera.hpp"

namespace exoservo::robotsim {

struct ServerCameraConfig {
  kinematics::RobotModel true_model;  ///< the plant's kinematics (its lengths and tool offset)
  vision::CameraModel camera;         ///< the true lens (the intrinsics file's, with its focal error)
  vision::TagBundle bundle;
  vision::SimulatedCameraConfig simulated;
  core::Isometry3 T_base_cam = core::Isometry3::Identity();  ///< where the camera really is
  std::string host = "127.0.0.1";
  std::uint16_t port = 0;  ///< 0: one the OS picks
  std::uint64_t seed = 1;
  int jpeg_quality = 90;
};

struct ServerCameraCounts {
  std::uint64_t exposed = 0;  ///< frames the cycle exposed
  std::uint64_t skipped = 0;  ///< exposures the render thread was still busy for (not rendered)
  std::uint64_t published = 0;
  std::uint64_t sent = 0;     ///< frames sent, all clients together
  double render_ms_max = 0.0; ///< render and encode, the longest
};

class ServerCamera {
 public:
  explicit ServerCamera(ServerCameraConfig config);
  ~ServerCamera();
  ServerCamera(const ServerCamera&) = delete;
  ServerCamera& operator=(const ServerCamera&) = delete;

  /// The robot's cycle, every tick: exposes a frame at the camera's rate with the plant's true
  /// joint positions at t. Never waits for the render thread.
  void tick(double t, const core::Vector7& q_true) noexcept;
  std::string url() const;
  ServerCameraCounts counts() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace exoservo::robotsim
