// The simulated camera hooked to the plant: it exposes a frame of the hand at the camera's rate
// from the plant's true tool pose; the camera's latency later the frame reaches the host, the
// tracker measures it (with the loop's latest prediction, read from the mailbox, as the pose
// prior), and the measurement is posted to the loop's mailbox. It runs on the loop's thread between ticks; a live camera and
// tracker use the same mailbox from their own threads.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "exoservo/core/measurement_mailbox.hpp"
#include "exoservo/vision/simulated_camera.hpp"
#include "exoservo/vision/tag_tracker.hpp"

namespace exoservo::sim {

enum class CameraMode { kOff, kRendered, kIdeal };

/// Camera faults beyond blackouts (the fault matrix), each a list of loop-time windows
/// [start, end): the view frozen as it was at the window's start (a camera repeating an old
/// scene, with new timestamps); the tag pose replaced by the planar ambiguity's other solution
/// (the measured frame's z axis mirrored about the line of sight); measurements arriving
/// `latency_spike_s` late.
struct CameraFaults {
  std::vector<std::pair<double, double>> freezes;
  std::vector<std::pair<double, double>> flips;
  std::vector<std::pair<double, double>> latency_spikes;
  double latency_spike_s = 0.3;
};

struct CameraRigConfig {
  CameraMode mode = CameraMode::kOff;
  vision::CameraModel camera;
  vision::TagBundle bundle;
  vision::SimulatedCameraConfig simulated;
  vision::DetectorConfig detector;
  core::Isometry3 T_base_cam = core::Isometry3::Identity();  ///< where the camera really is
  /// Loop-time windows [start, end) in which the view is blocked (a therapist leaning in, the
  /// patient's other arm): frames captured then show no tag. Fault injection for the fallback.
  std::vector<std::pair<double, double>> blackouts;
  CameraFaults faults;
};

class CameraRig {
 public:
  CameraRig(CameraRigConfig config, std::uint64_t seed);

  /// Call every tick with the true tool (end-effector) pose in the base frame; exposes a frame
  /// when one is due.
  void capture(double t, const core::Isometry3& T_base_ee);
  /// Called with each rendered frame (a recording's cam0/ stream).
  void set_frame_sink(std::function<void(const vision::Frame&)> sink) { frame_sink_ = std::move(sink); }
  /// Tracks every frame that has reached the host by t, with the loop's newest prediction in
  /// `mailbox` as the tracker's prior, and posts the measurements to the mailbox, oldest first.
  void deliver(double t, core::MeasurementMailbox& mailbox);
  /// Renders with the rig's (true) intrinsics but measures with these (the calibration file's).
  void use_tracker_intrinsics(const vision::CameraModel& camera);
  /// Ideal mode: a focal-length error, the tracker's focal length over the true one. Read with
  /// the wrong focal length, a tag of known size is seen at its true lateral offset (X, Y) but at
  /// a depth this factor times the true one (the image of a point at (X, Y, Z) under f is the image
  /// of (X, Y, Z·f'/f) under f'): only the measured z scales, as the rendered camera's does (so an
  /// off-axis tag's bearing changes a little).
  void set_ideal_scale(double scale) noexcept { ideal_scale_ = scale; }

  const CameraRigConfig& config() const noexcept { return config_; }
  /// Frames exposed. Those still in flight when a session ends reach neither the host nor
  /// status_counts() (a few at most: latency × rate).
  int frames() const noexcept { return frames_; }
  int detections() const noexcept { return detections_; }
  /// Measurements by status (index: core::MeasurementStatus), dropped frames included.
  const std::array<int, 7>& status_counts() const noexcept { return status_counts_; }
  /// Capture-to-arrival time of each measurement delivered, ms.
  const std::vector<double>& latencies_ms() const noexcept { return latencies_ms_; }

 private:
  struct InFlight {
    double arrival;
    double captured;  // the true capture time (the measurement's stamp may be off)
    core::PoseMeasurement measurement;  // the stamp, and the status unless a frame is to be tracked
    std::optional<vision::Frame> frame;  // rendered: tracked on arrival
    bool flip = false;                   // captured in a flip window
  };
  void measure(double t, InFlight& f, core::MeasurementMailbox& mailbox);
  CameraRigConfig config_;
  std::unique_ptr<vision::SimulatedCamera> camera_;
  std::unique_ptr<vision::TagTracker> tracker_;
  double next_capture_ = 0.0;
  double ideal_scale_ = 1.0;
  double period_;
  std::deque<InFlight> in_flight_;
  int frames_ = 0;
  int detections_ = 0;
  std::array<int, 7> status_counts_{};
  std::vector<double> latencies_ms_;
  std::function<void(const vision::Frame&)> frame_sink_;
  std::optional<core::Isometry3> frozen_;  // the view held during a freeze window
  std::mt19937_64 timing_rng_;             // latency jitter and stamp noise
  double last_arrival_ = 0.0;
};

}  // namespace exoservo::sim
