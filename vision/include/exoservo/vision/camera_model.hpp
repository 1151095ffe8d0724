// Pinhole camera with radial–tangential (Brown–Conrady) distortion, OpenCV's five-coefficient
// model (k1, k2, p1, p2, k3), or a fisheye lens, OpenCV's equidistant model (cv::fisheye: k1..k4).
// Written out here, not called through OpenCV, because the tracker and the simulated camera
// evaluate it per point in tight loops and it keeps OpenCV out of this header;
// tests/vision/camera_model_test.cpp checks it against cv::projectPoints / cv::undistortPoints
// and cv::fisheye::projectPoints / cv::fisheye::undistortPoints.
#pragma once

#include <string>

#include "exoservo/core/types.hpp"

namespace exoservo::vision {

using core::Vector2;
using core::Vector3;

/// Which distortion: radial–tangential (k1 k2 p1 p2 k3) or fisheye (equidistant, k1 k2 k3 k4).
enum class Lens { kRadialTangential, kFisheye };

struct CameraModel {
  Lens lens = Lens::kRadialTangential;
  int width = 0;
  int height = 0;
  double fx = 0.0;
  double fy = 0.0;
  double cx = 0.0;
  double cy = 0.0;
  double k1 = 0.0;
  double k2 = 0.0;
  double p1 = 0.0;
  double p2 = 0.0;
  double k3 = 0.0;
  double k4 = 0.0;        ///< fisheye only
  double rate_hz = 30.0;  ///< nominal frame rate
  std::string name;

  /// Distorts normalized coordinates (x/z, y/z).
  Vector2 distort(const Vector2& normalized) const noexcept;
  /// Inverts distort() by fixed-point iteration (OpenCV's method); converges for the mild
  /// distortion of real lenses inside the image.
  Vector2 undistort_normalized(const Vector2& distorted) const noexcept;
  /// A camera-frame point to its distorted pixel. z must be > 0.
  Vector2 project(const Vector3& p_cam) const noexcept;
  /// A pixel to the unit-depth ray (x, y, 1) through it, distortion removed.
  Vector3 unproject(const Vector2& pixel) const noexcept;
  /// A distorted pixel to where an ideal pinhole camera with the same K would see it.
  Vector2 undistort_pixel(const Vector2& pixel) const noexcept;
  bool has_distortion() const noexcept {
    return lens == Lens::kFisheye || k1 != 0.0 || k2 != 0.0 || p1 != 0.0 || p2 != 0.0 || k3 != 0.0;
  }
  /// No distortion at all (the simulated camera's pinhole option).
  void remove_distortion() noexcept {
    lens = Lens::kRadialTangential;
    k1 = k2 = p1 = p2 = k3 = k4 = 0.0;
  }

  /// The first thing wrong with the parameters, as {field, problem}; {"", ""} when they are usable
  /// (finite, positive focal lengths, a plausible image size, the principal point inside it).
  struct Problem {
    std::string field;
    std::string message;
  };
  Problem problem() const;
  /// Throws InputError naming `where` if problem() finds one.
  void validate(const std::string& where) const;
};

/// A camera pose in the base frame from where it is, what it looks at and which base direction
/// shows as "up" in the image (camera frame: z along the optical axis, y down in the image).
/// Throws InputError when the view and the up direction are parallel.
core::Isometry3 look_at(const core::Vector3& position, const core::Vector3& target, const core::Vector3& image_up);

}  // namespace exoservo::vision
