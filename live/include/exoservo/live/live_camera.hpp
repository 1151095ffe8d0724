// The camera of a live run: a capture thread reads the source (vision::FrameSource: an MJPEG or
// RTSP stream, a V4L2 camera, a Kinect, a video file or a dataset's cam0) and stamps each frame
// on the session's clock as it arrives (a recording — file or folder — is released frame by frame
// at its own timestamps from the session's start instead); a tracker thread takes the newest frame, measures it
// with the loop's newest prediction as its prior, and posts the measurement to the loop's
// mailbox (the tracker is the mailbox's one producer). A frame the tracker had no time for is
// replaced by the next (counted): a camera in a control loop must give the present, not a
// backlog. Neither thread is a real-time thread; the tick only ever sees the mailbox.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "exoservo/core/clock.hpp"
#include "exoservo/core/measurement_mailbox.hpp"
#include "exoservo/vision/frame_source.hpp"
#include "exoservo/vision/tag_tracker.hpp"

namespace exoservo::live {

struct LiveCameraConfig {
  vision::CameraModel intrinsics;  ///< the tracker's lens (a calibration's, or the intrinsics file's)
  vision::TagBundle bundle;
  vision::DetectorConfig detector;
  /// The source's known capture-to-delivery delay, subtracted from each frame's arrival to stamp
  /// its capture: a stream carries no capture time. 0: stamped at arrival.
  double latency_s = 0.0;
};

struct LiveCameraCounts {
  std::uint64_t frames = 0;        ///< read from the source during the session
  std::uint64_t before_start = 0;  ///< read before the session's first tick (not measured)
  std::uint64_t skipped = 0;       ///< replaced by a newer frame before the tracker took them
  std::uint64_t measured = 0;      ///< measured and posted to the mailbox
  std::uint64_t detections = 0;    ///< of those, valid poses
  std::array<int, 7> status_counts{};  ///< index: core::MeasurementStatus
  std::vector<double> delay_ms;    ///< capture stamp → posted, each measurement
  double first_s = 0.0;            ///< session time of the first and last frame
  double last_s = 0.0;
  std::string ended;               ///< why the source ended during the session; empty if it did not
};

class LiveCamera {
 public:
  /// Opens nothing: `source` is open. Reads its first frame at once and checks its size against
  /// the intrinsics (InputError naming `describe`), so that a camera that gives no image, or
  /// another camera's, is refused before the robot is contacted. Starts both threads.
  LiveCamera(std::unique_ptr<vision::FrameSource> source, const std::string& describe, LiveCameraConfig config,
             core::MeasurementMailbox& mailbox);
  ~LiveCamera();
  LiveCamera(const LiveCamera&) = delete;
  LiveCamera& operator=(const LiveCamera&) = delete;

  /// From the loop's thread at its first tick: frames from now on are stamped on `clock` and
  /// measured; before it they are read and dropped (counted). `clock` must outlive stop().
  void begin(const core::Clock& clock) noexcept;
  /// Called with each frame of the session on the capture thread (a recording's cam0 stream). Set
  /// before begin().
  void set_frame_sink(std::function<void(const vision::Frame&)> sink);
  /// Frames read so far in the session (for the status line).
  std::uint64_t frames() const noexcept;
  /// Stops and joins both threads (the capture thread may take one frame period, or its source's
  /// read timeout for a stream that has gone silent).
  void stop();
  /// After stop().
  const LiveCameraCounts& counts() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace exoservo::live
