#include "exoservo/core/pose_measurement.hpp"

namespace exoservo::core {

const char* to_string(MeasurementStatus status) noexcept {
  switch (status) {
    case MeasurementStatus::kValid:
      return "valid";
    case MeasurementStatus::kNoTags:
      return "no tags";
    case MeasurementStatus::kAmbiguous:
      return "ambiguous planar pose";
    case MeasurementStatus::kRotationJump:
      return "rotation jump";
    case MeasurementStatus::kHighReprojection:
      return "high reprojection error";
    case MeasurementStatus::kBadFrame:
      return "bad frame";
    case MeasurementStatus::kDropped:
      return "frame dropped";
  }
  return "unknown";
}

}  // namespace exoservo::core
