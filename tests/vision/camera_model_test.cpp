#include "exoservo/vision/camera_model.hpp"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <random>

#include "exoservo/core/error.hpp"
#include "exoservo/vision/camera_file.hpp"
#include "fisheye_camera.hpp"
#include "models.hpp"
#include "vision_defaults.hpp"

namespace exoservo::vision {
namespace {

cv::Mat K_of(const CameraModel& c) { return (cv::Mat_<double>(3, 3) << c.fx, 0, c.cx, 0, c.fy, c.cy, 0, 0, 1); }
cv::Mat D_of(const CameraModel& c) { return (cv::Mat_<double>(1, 5) << c.k1, c.k2, c.p1, c.p2, c.k3); }

TEST(CameraModel, ProjectionAgreesWithOpenCv) {
  const CameraModel cam = testing::shipped_kinect();
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<cv::Point3d> points;
  for (int i = 0; i < 200; ++i) {
    const double z = 0.5 + 1.5 * (u(rng) + 1) / 2;
    points.emplace_back(0.5 * u(rng) * z, 0.4 * u(rng) * z, z);
  }
  std::vector<cv::Point2d> reference;
  cv::projectPoints(points, cv::Mat::zeros(3, 1, CV_64F), cv::Mat::zeros(3, 1, CV_64F), K_of(cam), D_of(cam),
                    reference);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vector2 p = cam.project(Vector3(points[i].x, points[i].y, points[i].z));
    EXPECT_NEAR(p.x(), reference[i].x, 1e-9);
    EXPECT_NEAR(p.y(), reference[i].y, 1e-9);
  }
}

TEST(CameraModel, UndistortionAgreesWithOpenCvAndInvertsProjection) {
  const CameraModel cam = testing::shipped_kinect();
  std::vector<cv::Point2d> pixels;
  for (int v = 0; v < cam.height; v += 37) {
    for (int u = 0; u < cam.width; u += 41) {
      pixels.emplace_back(u, v);
    }
  }
  std::vector<cv::Point2d> reference;
  // OpenCV's default stops after 5 iterations; ask it to converge, as this model does.
  cv::undistortPoints(pixels, reference, K_of(cam), D_of(cam), cv::noArray(), K_of(cam),
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-14));
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    const Vector2 undistorted = cam.undistort_pixel(Vector2(pixels[i].x, pixels[i].y));
    EXPECT_NEAR(undistorted.x(), reference[i].x, 1e-6) << pixels[i];
    EXPECT_NEAR(undistorted.y(), reference[i].y, 1e-6) << pixels[i];
    // unproject then project returns the pixel.
    const Vector2 back = cam.project(cam.unproject(Vector2(pixels[i].x, pixels[i].y)));
    EXPECT_NEAR((back - Vector2(pixels[i].x, pixels[i].y)).norm(), 0.0, 1e-6) << pixels[i];
  }
}

// The fisheye lens against OpenCV's own fisheye model: projection and its inverse.
TEST(CameraModel, FisheyeAgreesWithOpenCvFisheye) {
  const CameraModel cam = testing::fisheye_camera();
  const cv::Mat D = (cv::Mat_<double>(1, 4) << cam.k1, cam.k2, cam.k3, cam.k4);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<cv::Point3d> points;
  for (int i = 0; i < 200; ++i) {
    const double z = 0.5 + (u(rng) + 1) / 2;
    points.emplace_back(1.2 * u(rng) * z, 0.9 * u(rng) * z, z);  // out to 60° off the axis
  }
  std::vector<cv::Point2d> reference;
  cv::fisheye::projectPoints(points, reference, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K_of(cam), D);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vector2 p = cam.project(Vector3(points[i].x, points[i].y, points[i].z));
    EXPECT_NEAR(p.x(), reference[i].x, 1e-9);
    EXPECT_NEAR(p.y(), reference[i].y, 1e-9);
  }
  std::vector<cv::Point2d> pixels;
  for (int v = 0; v < cam.height; v += 37) {
    for (int uu = 0; uu < cam.width; uu += 41) {
      pixels.emplace_back(uu, v);
    }
  }
  std::vector<cv::Point2d> ideal;
  cv::fisheye::undistortPoints(pixels, ideal, K_of(cam), D, cv::noArray(), K_of(cam));
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    const Vector2 undistorted = cam.undistort_pixel(Vector2(pixels[i].x, pixels[i].y));
    EXPECT_NEAR(undistorted.x(), ideal[i].x, 1e-4) << pixels[i];  // OpenCV stops after 10 iterations
    EXPECT_NEAR(undistorted.y(), ideal[i].y, 1e-4) << pixels[i];
    const Vector2 back = cam.project(cam.unproject(Vector2(pixels[i].x, pixels[i].y)));
    EXPECT_NEAR((back - Vector2(pixels[i].x, pixels[i].y)).norm(), 0.0, 1e-6) << pixels[i];
  }
  CameraModel tangential = cam;
  tangential.p1 = 0.001;
  EXPECT_NE(tangential.problem().message.find("tangential"), std::string::npos);
}

TEST(CameraModel, ValidationNamesTheProblem) {
  CameraModel cam = testing::shipped_kinect();
  EXPECT_NO_THROW(cam.validate("kinect"));
  cam.fx = -500;
  EXPECT_EQ(cam.problem().field, "camera_matrix");
  EXPECT_THROW(cam.validate("kinect"), InputError);
  cam = testing::shipped_kinect();
  cam.width = 0;
  EXPECT_EQ(cam.problem().field, "image_width");
  cam = testing::shipped_kinect();
  cam.k2 = std::nan("");
  EXPECT_EQ(cam.problem().field, "distortion_coefficients");
}

}  // namespace
}  // namespace exoservo::vision
