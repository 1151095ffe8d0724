#include "exoservo/vision/camera_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <opencv2/core.hpp>

#include "exoservo/core/error.hpp"
#include "fisheye_camera.hpp"
#include "models.hpp"

namespace exoservo::vision {
namespace {

std::string temp(const std::string& name) { return ::testing::TempDir() + "/" + std::to_string(getpid()) + "_" + name; }

std::string error_of(const std::string& path) {
  try {
    load_camera(path);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "accepted";
}

// Writes intrinsics the way OpenCV's calibration sample does (cv::FileStorage).
void write_like_opencv_sample(const std::string& path, double fx) {
  cv::FileStorage fs(path, cv::FileStorage::WRITE);
  fs << "calibration_time"
     << "Mon Dec 14 2026";
  fs << "image_width" << 640 << "image_height" << 480;
  fs << "camera_matrix" << (cv::Mat_<double>(3, 3) << fx, 0, 320, 0, 520, 240, 0, 0, 1);
  fs << "distortion_coefficients" << (cv::Mat_<double>(5, 1) << 0.1, -0.2, 0.001, 0.002, 0.05);
  fs << "avg_reprojection_error" << 0.3;
}

TEST(CameraFile, ReadsTheShippedKinectIntrinsics) {
  const CameraModel cam = load_camera(testing::shipped_file("cameras", "kinect-v1"));
  EXPECT_EQ(cam.width, 640);
  EXPECT_EQ(cam.height, 480);
  EXPECT_NEAR(cam.fx, 529.215, 1e-9);
  EXPECT_NEAR(cam.k1, 0.2645, 1e-12);
  EXPECT_EQ(cam.rate_hz, 30.0);
}

TEST(CameraFile, ReadsOpenCvFileStorageYamlAndXml) {
  for (const char* ext : {".yaml", ".xml"}) {
    const std::string path = temp(std::string("opencv") + ext);
    write_like_opencv_sample(path, 515.0);
    const CameraModel cam = load_camera(path);
    EXPECT_EQ(cam.fx, 515.0) << ext;
    EXPECT_EQ(cam.fy, 520.0) << ext;
    EXPECT_EQ(cam.cx, 320.0);
    EXPECT_EQ(cam.k3, 0.05);
    EXPECT_EQ(cam.p2, 0.002);
  }
}

TEST(CameraFile, WritesOpenCvFormatThatReadsBack) {
  CameraModel cam = load_camera(testing::shipped_file("cameras", "kinect-v1"));
  const std::string path = temp("roundtrip.yaml");
  save_camera(path, cam, CameraFileFormat::kOpenCv);
  const CameraModel back = load_camera(path);
  EXPECT_EQ(back.fx, cam.fx);
  EXPECT_EQ(back.cy, cam.cy);
  EXPECT_EQ(back.k2, cam.k2);
  EXPECT_EQ(back.width, cam.width);
  // and OpenCV itself reads it
  cv::FileStorage fs(path, cv::FileStorage::READ);
  cv::Mat K;
  fs["camera_matrix"] >> K;
  EXPECT_EQ(K.at<double>(0, 0), cam.fx);
}

// The ROS form reads back bit for bit through the ROS reader (the shipped camera is one).
TEST(CameraFile, WritesRosCameraInfoThatReadsBackExactly) {
  CameraModel cam = load_camera(testing::shipped_file("cameras", "kinect-v1"));
  cam.fx = 1.0 / 3.0 * 1590.0;
  cam.k1 = -0.1234567890123457;
  cam.rate_hz = 29.97;
  const std::string path = temp("roundtrip.camera_info.yaml");
  save_camera(path, cam, CameraFileFormat::kRos);
  const CameraModel back = load_camera(path);
  for (const auto& [a, b] : {std::pair{back.fx, cam.fx}, {back.fy, cam.fy}, {back.cx, cam.cx}, {back.cy, cam.cy},
                             {back.k1, cam.k1}, {back.k2, cam.k2}, {back.p1, cam.p1}, {back.p2, cam.p2},
                             {back.k3, cam.k3}, {back.rate_hz, cam.rate_hz}}) {
    EXPECT_EQ(a, b);
  }
  EXPECT_EQ(back.width, cam.width);
  EXPECT_EQ(back.height, cam.height);
  EXPECT_EQ(back.name, cam.name);
}

// A fisheye lens reads back bit for bit from both forms, and stays a fisheye.
TEST(CameraFile, AFisheyeLensReadsBackFromBothForms) {
  const CameraModel cam = testing::fisheye_camera();
  for (const CameraFileFormat format : {CameraFileFormat::kOpenCv, CameraFileFormat::kRos}) {
    const std::string path = temp(format == CameraFileFormat::kOpenCv ? "fisheye.yaml" : "fisheye.camera_info.yaml");
    save_camera(path, cam, format);
    const CameraModel back = load_camera(path);
    EXPECT_EQ(back.lens, Lens::kFisheye);
    for (const auto& [a, b] : {std::pair{back.fx, cam.fx}, {back.cy, cam.cy}, {back.k1, cam.k1}, {back.k2, cam.k2},
                               {back.k3, cam.k3}, {back.k4, cam.k4}, {back.p1, 0.0}}) {
      EXPECT_EQ(a, b);
    }
  }
}

TEST(CameraFile, RejectsMissingAndMalformedFieldsNamingThem) {
  const std::string negative = temp("negative.yaml");
  write_like_opencv_sample(negative, -515.0);
  EXPECT_NE(error_of(negative).find("camera_matrix: focal lengths must be positive"), std::string::npos)
      << error_of(negative);

  const std::string missing = temp("missing.yaml");
  {
    cv::FileStorage fs(missing, cv::FileStorage::WRITE);
    fs << "image_width" << 640 << "image_height" << 480;
    fs << "camera_matrix" << cv::Mat::eye(3, 3, CV_64F);
  }
  EXPECT_NE(error_of(missing).find("distortion_coefficients: missing field"), std::string::npos) << error_of(missing);

  const std::string ros = temp("ros.yaml");
  std::ofstream(ros) << "image_width: 640\nimage_height: 480\ncamera_matrix: {rows: 3, cols: 3, data: [1, 0, 2]}\n"
                        "distortion_coefficients: {rows: 1, cols: 5, data: [0, 0, 0, 0, 0]}\n";
  EXPECT_NE(error_of(ros).find("camera_matrix.data: expected a list of 9 items"), std::string::npos) << error_of(ros);

  const std::string garbage = temp("garbage.xml");
  std::ofstream(garbage) << "<?xml version=\"1.0\"?><opencv_storage><camera_matrix>oops";
  EXPECT_NE(error_of(garbage).find("OpenCV cannot parse"), std::string::npos) << error_of(garbage);
  EXPECT_NE(error_of("/nonexistent/cam.yaml").find("cannot open"), std::string::npos);
}

}  // namespace
}  // namespace exoservo::vision
