// The one place vision converts between its plain Image and cv::Mat (DESIGN.md: conversions
// live in one file per module).
#pragma once

#include <opencv2/core.hpp>

#include "exoservo/vision/image.hpp"

namespace exoservo::vision {

/// A cv::Mat header over the image's buffer (no copy; the image must outlive it).
cv::Mat as_mat(const Image& image);
/// Copies an 8-bit cv::Mat (1, 3 or 4 channels) into an Image.
Image from_mat(const cv::Mat& mat);

}  // namespace exoservo::vision
