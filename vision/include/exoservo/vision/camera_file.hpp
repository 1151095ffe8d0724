// Intrinsics files. Read: OpenCV FileStorage YAML or XML as OpenCV's calibration sample writes it
// (camera_matrix, distortion_coefficients, image_width, image_height), and ROS camera_info YAML
// (image_width, image_height, camera_matrix.data, distortion_coefficients.data or D). A fisheye
// lens: `distortion_model: fisheye` and 4 coefficients in the FileStorage form (exoservo's key),
// `distortion_model: equidistant` in camera_info (ROS's). Write: both forms. A missing or
// malformed field is an error naming it.
#pragma once

#include <string>

#include "exoservo/vision/camera_model.hpp"

namespace exoservo::vision {

CameraModel load_camera(const std::string& path);
enum class CameraFileFormat { kOpenCv, kRos };

/// The file's text in either format, every number exact (a calibration writes both, then moves
/// them into place whole).
std::string camera_file_text(const CameraModel& camera, CameraFileFormat format);
/// Writes camera_file_text to `path` (not atomically: a test's or a tool's scratch file).
void save_camera(const std::string& path, const CameraModel& camera, CameraFileFormat format);

}  // namespace exoservo::vision
