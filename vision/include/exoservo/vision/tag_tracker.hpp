// From a frame to a PoseMeasurement of the tag bundle. ViSP's vpDetectorAprilTag finds the tags
// (hidden here); the corners are undistorted; the bundle pose is solved from every visible tag's
// corners at once; the planar ambiguity is resolved by a pose prior or temporal consistency, and
// reported when it cannot be. Searches a region of interest around the predicted tags first,
// then the full frame.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "exoservo/core/pose_measurement.hpp"
#include "exoservo/vision/camera_model.hpp"
#include "exoservo/vision/image.hpp"
#include "exoservo/vision/tag_bundle.hpp"

namespace exoservo::vision {

struct DetectorConfig {
  /// apriltag quad_decimate for full-frame searches. 1.5 keeps the whole frame under 6 ms on one
  /// core and still finds 99 % of 6 cm tags out to 1.5 m (decoding and corners use full resolution).
  float decimate = 1.5f;
  float roi_decimate = 1.0f;  ///< the same inside a region of interest (small: full resolution)
  int threads = 1;
  double sharpening = 0.25;  ///< apriltag decode_sharpening
  bool roi_tracking = true;
  double roi_margin = 0.5;  ///< extra border around the predicted tags, as a fraction of their extent
  int roi_min_margin_px = 24;
  /// A pose older than this does not count as the temporal reference for the ambiguity.
  double temporal_window_s = 0.5;
  /// Fastest plausible hand rotation between two frames, rad/s (a larger jump is reported).
  double max_rotation_rate = 6.0;
  /// Candidates whose reprojection error is within factor × best + slack compete on prior and
  /// temporal consistency; without either, a second solution among them makes the pose ambiguous.
  double ambiguity_factor = 1.5;
  double ambiguity_slack_px = 0.3;
  double max_reprojection_px = 3.0;
};

/// Reads the `detector:` keys of a tracker file (config/vision/default.yaml).
DetectorConfig load_detector_config(const std::string& path);

class TagTracker {
 public:
  TagTracker(CameraModel camera, TagBundle bundle, DetectorConfig config = {});
  ~TagTracker();
  TagTracker(const TagTracker&) = delete;
  TagTracker& operator=(const TagTracker&) = delete;

  /// Detects and solves. `prior` is a predicted T_cam_ee (from the kinematics, or nothing): it
  /// steers the ROI and decides the planar ambiguity. A malformed frame gives kBadFrame; the
  /// detector never sees it.
  core::PoseMeasurement track(const Frame& frame, const std::optional<core::Isometry3>& prior = std::nullopt);

  /// Every tag of the bundle's family in the frame, bundle member or not, each with its own pose
  /// for a tag of `tag_size` (m; bundle members use their own size), the better-fitting planar
  /// solution. Full frame, no history. Throws InputError on a malformed frame.
  std::vector<core::TagObservation> detect_all(const Frame& frame, double tag_size);

  /// Forget the last pose (the next frame is searched in full and decided without history).
  void reset();

  const CameraModel& camera() const noexcept { return camera_; }
  const TagBundle& bundle() const noexcept { return bundle_; }

 private:
  struct Impl;
  CameraModel camera_;
  TagBundle bundle_;
  DetectorConfig config_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace exoservo::vision
