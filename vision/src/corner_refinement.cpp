#include "corner_refinement.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <vector>

namespace exoservo::vision {
namespace {

double bilinear(const cv::Mat& gray, double u, double v, bool& inside) {
  const int x0 = static_cast<int>(std::floor(u));
  const int y0 = static_cast<int>(std::floor(v));
  if (x0 < 0 || y0 < 0 || x0 + 1 >= gray.cols || y0 + 1 >= gray.rows) {
    inside = false;
    return 0.0;
  }
  const double fx = u - x0;
  const double fy = v - y0;
  const std::uint8_t* r0 = gray.ptr<std::uint8_t>(y0);
  const std::uint8_t* r1 = gray.ptr<std::uint8_t>(y0 + 1);
  return (1 - fy) * ((1 - fx) * r0[x0] + fx * r0[x0 + 1]) + fy * ((1 - fx) * r1[x0] + fx * r1[x0 + 1]);
}

struct Line {
  Vector2 point;
  Vector2 direction;
};

// Total least squares through the points (the principal axis of their scatter).
Line fit_line(const std::vector<Vector2>& points) {
  Vector2 mean = Vector2::Zero();
  for (const Vector2& p : points) {
    mean += p;
  }
  mean /= static_cast<double>(points.size());
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const Vector2& p : points) {
    scatter += (p - mean) * (p - mean).transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(scatter);
  return {mean, eig.eigenvectors().col(1)};
}

bool intersect(const Line& a, const Line& b, Vector2& out) {
  // a.point + s a.direction = b.point + t b.direction
  Eigen::Matrix2d A;
  A << a.direction, -b.direction;
  if (std::abs(A.determinant()) < 1e-9) {
    return false;
  }
  const Vector2 st = A.inverse() * (b.point - a.point);
  out = a.point + st[0] * a.direction;
  return true;
}

}  // namespace

RefinedCorners refine_corners(const cv::Mat& gray, const std::array<Vector2, 4>& corners, int cells_across,
                              const CameraModel& camera) {
  RefinedCorners out;
  const Vector2 centre = 0.25 * (corners[0] + corners[1] + corners[2] + corners[3]);
  std::array<Line, 4> lines;
  for (std::size_t k = 0; k < 4; ++k) {
    const Vector2 a = corners[k];
    const Vector2 b = corners[(k + 1) % 4];
    const double length = (b - a).norm();
    const double cell = length / cells_across;
    // Look at most 0.8 cell each way: inside is the black border, outside the white ring; beyond
    // either lies another edge.
    const double reach = std::min(3.0, 0.8 * cell);
    if (length < 8.0 || reach < 0.75) {
      return out;
    }
    const Vector2 along = (b - a) / length;
    Vector2 normal(-along.y(), along.x());
    if (normal.dot(0.5 * (a + b) - centre) < 0) {
      normal = -normal;  // outward
    }
    std::vector<Vector2> points;
    const int samples = std::max(8, static_cast<int>(0.7 * length));
    constexpr double kStep = 0.25;
    const int steps = static_cast<int>(reach / kStep);
    std::vector<double> profile(static_cast<std::size_t>(2 * steps + 1));
    for (int i = 0; i < samples; ++i) {
      const Vector2 p = a + (0.15 + 0.7 * (i + 0.5) / samples) * (b - a);
      bool inside = true;
      for (int s = -steps; s <= steps; ++s) {
        const Vector2 q = p + (s * kStep) * normal;
        profile[static_cast<std::size_t>(s + steps)] = bilinear(gray, q.x(), q.y(), inside);
      }
      if (!inside) {
        continue;
      }
      const double dark = *std::min_element(profile.begin(), profile.begin() + steps);
      const double light = *std::max_element(profile.begin() + steps + 1, profile.end());
      if (light - dark < 20.0) {
        continue;  // no edge here (occluded, or washed out)
      }
      const double threshold = 0.5 * (dark + light);
      // The crossing nearest the predicted edge, linearly interpolated between samples.
      double best = 1e9;
      for (int s = 0; s < 2 * steps; ++s) {
        const double v0 = profile[static_cast<std::size_t>(s)];
        const double v1 = profile[static_cast<std::size_t>(s + 1)];
        if ((v0 - threshold) * (v1 - threshold) <= 0.0 && v1 != v0) {
          const double offset = (s - steps + (threshold - v0) / (v1 - v0)) * kStep;
          if (std::abs(offset) < std::abs(best)) {
            best = offset;
          }
        }
      }
      if (std::abs(best) <= reach) {
        points.push_back(camera.undistort_pixel(p + best * normal));
      }
    }
    if (points.size() < 5) {
      return out;
    }
    lines[k] = fit_line(points);
  }
  for (std::size_t k = 0; k < 4; ++k) {
    // Corner k joins the edge before it (k−1 → k) and the edge after it (k → k+1).
    Vector2 c;
    if (!intersect(lines[(k + 3) % 4], lines[k], c)) {
      return out;
    }
    out.undistorted[k] = c;
    const Vector3 ray((c.x() - camera.cx) / camera.fx, (c.y() - camera.cy) / camera.fy, 1.0);
    out.distorted[k] = camera.project(ray);
    if ((out.distorted[k] - corners[k]).norm() > 1.5) {
      return out;
    }
  }
  out.ok = true;
  return out;
}

}  // namespace exoservo::vision
