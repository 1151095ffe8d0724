// Detected views as OpenCV's calibrateCamera takes them, for the tests and the benchmark that
// check the intrinsics solve against it (views without detections left out).
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "exoservo/calibration/intrinsics.hpp"

namespace exoservo::testing {

struct OpenCvViews {
  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> image;
};

inline OpenCvViews opencv_views(const std::vector<calibration::ViewDetections>& detections) {
  OpenCvViews v;
  for (const calibration::ViewDetections& d : detections) {
    if (d.pixels.empty()) {
      continue;
    }
    v.object.emplace_back();
    v.image.emplace_back();
    for (std::size_t k = 0; k < d.pixels.size(); ++k) {
      v.object.back().emplace_back(static_cast<float>(d.points[k].x()), static_cast<float>(d.points[k].y()),
                                   static_cast<float>(d.points[k].z()));
      v.image.back().emplace_back(static_cast<float>(d.pixels[k].x()), static_cast<float>(d.pixels[k].y()));
    }
  }
  return v;
}

}  // namespace exoservo::testing
