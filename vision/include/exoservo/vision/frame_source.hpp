// Where frames come from. One interface: each frame has a capture time and a sequence number.
//   v4l2:/dev/videoN or an integer index   a camera through OpenCV VideoCapture
//   file:PATH or a video file path         a video file through VideoCapture
//   rtsp://..., http://...                  a network stream through VideoCapture
//   a folder                                images in natural name order (frame2 before frame10);
//                                           timestamps from the folder's timestamps.csv (file,t_s)
//                                           or a fixed rate
//   kinect or kinect:N                      Kinect v1 through libfreenect (RGB + registered depth)
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "exoservo/vision/image.hpp"

namespace exoservo::vision {

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  /// The next frame, or nullopt at the end of a file or folder. Throws InputError on a frame that
  /// cannot be read (the message names it), so a corrupt file never reaches the detector.
  virtual std::optional<Frame> next() = 0;
  virtual std::string describe() const = 0;
  /// A camera or a stream (frames come at their own pace, stamped as they arrive), not a recording
  /// (a file or folder, read as fast as asked, with its own timestamps).
  virtual bool live() const noexcept { return false; }
};

/// Opens the source `spec` describes (see above). `rate_hz` sets timestamps where the source has
/// none (folders without timestamps.csv). Throws InputError when it cannot be opened.
std::unique_ptr<FrameSource> open_frame_source(const std::string& spec, double rate_hz = 30.0);

/// Whether this build has Kinect v1 support (libfreenect was found).
bool kinect_supported() noexcept;

}  // namespace exoservo::vision
