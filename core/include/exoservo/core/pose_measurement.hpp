// What the vision pipeline hands the loop: a timestamped, quality-rated pose of the hand. The loop
// never sees an image (DESIGN.md). Fixed size, so it can cross a lock-free mailbox by value.
#pragma once

#include <array>
#include <cstdint>

#include "exoservo/core/types.hpp"

namespace exoservo::core {

/// Why a measurement is, or is not, usable.
enum class MeasurementStatus : int {
  kValid = 0,
  kNoTags,            ///< no tag of the bundle in the frame
  kAmbiguous,         ///< two planar pose solutions fit equally well and nothing chose between them
  kRotationJump,      ///< the best solution jumps from the last pose faster than a hand can turn
  kHighReprojection,  ///< the corners do not fit the bundle
  kBadFrame,          ///< the frame itself was malformed (size, channels)
  kDropped,           ///< the camera produced no frame (simulated drop)
};

const char* to_string(MeasurementStatus status) noexcept;

struct TagObservation {
  int id = -1;
  std::array<Vector2, 4> corners{};             ///< pixels, as detected (distorted image), tag corner order
  Isometry3 T_cam_tag = Isometry3::Identity();  ///< this tag alone (planar solution chosen with the bundle's)
  double reprojection_error_px = 0.0;           ///< RMS over this tag's corners, bundle pose
  double decision_margin = 0.0;                 ///< apriltag's sense, 0–255
};

struct PoseMeasurement {
  static constexpr int kMaxTags = 8;
  double t_capture = 0.0;      ///< s, when the image was exposed (not when it arrived)
  std::uint64_t sequence = 0;  ///< frame number from the source
  MeasurementStatus status = MeasurementStatus::kNoTags;
  bool valid() const noexcept { return status == MeasurementStatus::kValid; }
  Isometry3 T_cam_tag = Isometry3::Identity();  ///< bundle frame (= the end effector) in the camera
  double reprojection_error_px = 0.0;           ///< RMS over all corners used
  double decision_margin = 0.0;                 ///< smallest over the tags used
  /// Reprojection error of the best rejected planar solution over that of the chosen one (≥ 1;
  /// near 1 means the pose was ambiguous from the image alone).
  double ambiguity_ratio = 0.0;
  bool used_roi = false;  ///< found in the predicted region of interest (not the full frame)
  int tag_count = 0;
  std::array<TagObservation, kMaxTags> tags{};
};

}  // namespace exoservo::core
