// Intrinsics files. Read: OpenCV FileStorage YAML or XML as OpenCV's calibration sample writes it
// (camera_matrix, distortion_coefficients, image_width, image_height), and ROS camera_info YAML
// (image_width, image_height, camera_matrix.data, distortion_coefficients.data or D). Write: the
// OpenCV FileStorage form. A missing or malformed field is an error naming it.
#pragma once

#include <string>

#include "exoservo/vision/camera_model.hpp"

namespace exoservo::vision {

CameraModel load_camera(const std::string& path);
void save_camera_opencv(const std::string& path, const CameraModel& camera);

}  // namespace exoservo::vision
