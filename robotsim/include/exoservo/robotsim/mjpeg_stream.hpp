// A camera published the way IP cameras publish it: MJPEG over HTTP (one multipart/x-mixed-replace
// response, one JPEG per part), which OpenCV's video capture (FFmpeg) and any browser read.
// `robot-server --camera-stream PORT` publishes its rendered camera with it; `run --camera
// http://HOST:PORT/camera.mjpg` reads it. cpp-httplib serves; nothing of it crosses this header.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace exoservo::robotsim {

class MjpegStream {
 public:
  /// The stream's path on the server.
  static constexpr const char* kPath = "/camera.mjpg";

  /// Serves GET /camera.mjpg and GET / (what the server is) on host:port, from a thread of its
  /// own; port 0: one the OS picks (url() names it). Throws InputError when the address cannot be
  /// bound (in use, not this machine's).
  MjpegStream(const std::string& host, std::uint16_t port);
  ~MjpegStream();
  MjpegStream(const MjpegStream&) = delete;
  MjpegStream& operator=(const MjpegStream&) = delete;

  /// The newest frame, as a JPEG file's bytes. Every client is sent the newest frame it has not
  /// had: a slow client skips frames, it never falls behind (a camera streams the present).
  void publish(std::vector<std::uint8_t> jpeg);
  std::string url() const;
  /// Frames published, and frames sent to clients (all clients together).
  std::uint64_t published() const;
  std::uint64_t sent() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace exoservo::robotsim
