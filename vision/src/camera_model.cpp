#include "exoservo/vision/camera_model.hpp"

#include <cmath>

#include "exoservo/core/error.hpp"

namespace exoservo::vision {

namespace {

// θ_d = θ (1 + k1 θ² + k2 θ⁴ + k3 θ⁶ + k4 θ⁸), θ the angle from the optical axis (cv::fisheye).
double fisheye_theta_d(const CameraModel& c, double theta) noexcept {
  const double t2 = theta * theta;
  return theta * (1.0 + t2 * (c.k1 + t2 * (c.k2 + t2 * (c.k3 + t2 * c.k4))));
}

}  // namespace

Vector2 CameraModel::distort(const Vector2& n) const noexcept {
  if (lens == Lens::kFisheye) {
    const double r = n.norm();
    if (r < 1e-12) {
      return n;
    }
    return n * (fisheye_theta_d(*this, std::atan(r)) / r);
  }
  const double x = n.x();
  const double y = n.y();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
  return {x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x),
          y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y};
}

Vector2 CameraModel::undistort_normalized(const Vector2& d) const noexcept {
  if (lens == Lens::kFisheye) {
    // θ from θ_d by Newton's method (as cv::fisheye::undistortPoints), then r = tan θ.
    const double theta_d = d.norm();
    if (theta_d < 1e-12) {
      return d;
    }
    double theta = theta_d;
    for (int i = 0; i < 20; ++i) {
      const double t2 = theta * theta;
      const double slope = 1.0 + t2 * (3.0 * k1 + t2 * (5.0 * k2 + t2 * (7.0 * k3 + t2 * 9.0 * k4)));
      const double step = (fisheye_theta_d(*this, theta) - theta_d) / slope;
      theta -= step;
      if (std::abs(step) < 1e-15) {
        break;
      }
    }
    return d * (std::tan(theta) / theta_d);
  }
  // Fixed point x = (d − tangential(x)) / radial(x), as cv::undistortPoints does.
  Vector2 n = d;
  for (int i = 0; i < 20; ++i) {
    const double x = n.x();
    const double y = n.y();
    const double r2 = x * x + y * y;
    const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
    const double dx = 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x);
    const double dy = p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y;
    const Vector2 next((d.x() - dx) / radial, (d.y() - dy) / radial);
    if ((next - n).squaredNorm() < 1e-20) {  // 1e-10 in normalized units: about 5e-8 px
      return next;
    }
    n = next;
  }
  return n;
}

Vector2 CameraModel::project(const Vector3& p) const noexcept {
  const Vector2 d = distort(Vector2(p.x() / p.z(), p.y() / p.z()));
  return {fx * d.x() + cx, fy * d.y() + cy};
}

Vector3 CameraModel::unproject(const Vector2& pixel) const noexcept {
  const Vector2 n = undistort_normalized(Vector2((pixel.x() - cx) / fx, (pixel.y() - cy) / fy));
  return {n.x(), n.y(), 1.0};
}

Vector2 CameraModel::undistort_pixel(const Vector2& pixel) const noexcept {
  const Vector3 ray = unproject(pixel);
  return {fx * ray.x() + cx, fy * ray.y() + cy};
}

CameraModel::Problem CameraModel::problem() const {
  for (double v : {fx, fy, cx, cy}) {
    if (!std::isfinite(v)) {
      return {"camera_matrix", "must hold finite numbers"};
    }
  }
  for (double v : {k1, k2, p1, p2, k3, k4}) {
    if (!std::isfinite(v)) {
      return {"distortion_coefficients", "must be finite numbers"};
    }
  }
  if (lens == Lens::kFisheye && (p1 != 0.0 || p2 != 0.0)) {
    return {"distortion_coefficients", "a fisheye lens has no tangential terms (p1, p2)"};
  }
  if (lens == Lens::kRadialTangential && k4 != 0.0) {
    return {"distortion_coefficients", "k4 belongs to the fisheye model"};
  }
  if (!(fx > 0.0) || !(fy > 0.0)) {
    return {"camera_matrix",
            "focal lengths must be positive (fx = " + std::to_string(fx) + ", fy = " + std::to_string(fy) + ")"};
  }
  if (width <= 0 || height <= 0 || width > 20000 || height > 20000) {
    return {"image_width", "image size " + std::to_string(width) + "×" + std::to_string(height) + " is not plausible"};
  }
  if (cx < 0.0 || cx > width || cy < 0.0 || cy > height) {
    return {"camera_matrix", "the principal point lies outside the image"};
  }
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz)) {
    return {"frame_rate_hz", "frame rate must be positive"};
  }
  return {};
}

void CameraModel::validate(const std::string& where) const {
  const Problem p = problem();
  if (!p.message.empty()) {
    throw InputError(where + ": " + p.field + ": " + p.message);
  }
}

core::Isometry3 look_at(const core::Vector3& position, const core::Vector3& target, const core::Vector3& image_up) {
  const core::Vector3 z = (target - position).normalized();
  const core::Vector3 y = (-image_up + image_up.dot(z) * z).normalized();  // image down
  if (!z.allFinite() || !y.allFinite() || y.norm() < 0.5) {
    throw InputError("camera placement: the view direction and the image's up direction must not be parallel");
  }
  core::Isometry3 T = core::Isometry3::Identity();
  T.linear().col(0) = y.cross(z);
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.translation() = position;
  return T;
}

}  // namespace exoservo::vision
