#include "exoservo/calibration/intrinsics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/calib3d.hpp>

#include "exoservo/core/error.hpp"
#include "exoservo/sim/board_views.hpp"
#include "fisheye_camera.hpp"
#include "opencv_views.hpp"
#include "lens_projection.hpp"
#include "vision_defaults.hpp"

namespace exoservo::calibration {
namespace {

using sim::render_board_views;

const vision::Chessboard kBoard{9, 6, 0.025};

std::vector<ViewDetections> detect_all(const std::vector<sim::BoardView>& views) {
  std::vector<ViewDetections> d;
  for (std::size_t i = 0; i < views.size(); ++i) {
    d.push_back(detect_chessboard(views[i].image, kBoard, "view" + std::to_string(i)));
  }
  return d;
}

std::array<double, 10> params(const vision::CameraModel& c) { return lens_parameters(c); }

// The Ceres projection is the camera model's (written twice only because Ceres needs a template).
TEST(Intrinsics, TheSolvedProjectionIsTheCameraModels) {
  const vision::CameraModel camera = testing::shipped_kinect();
  const std::array<double, 10> k = params(camera);
  const double pose[6] = {0.1, -0.2, 0.05, 0.02, -0.03, 0.7};
  core::Isometry3 T = core::Isometry3::Identity();
  T.linear() = Eigen::AngleAxisd(core::Vector3(0.1, -0.2, 0.05).norm(), core::Vector3(0.1, -0.2, 0.05).normalized())
                   .toRotationMatrix();
  T.translation() = core::Vector3(0.02, -0.03, 0.7);
  for (const core::Vector3& X : kBoard.corners()) {
    const double x[3] = {X.x(), X.y(), X.z()};
    double uv[2];
    project_lens(k.data(), pose, x, false, uv);
    const core::Vector2 expected = camera.project(T * X);
    EXPECT_NEAR(uv[0], expected.x(), 1e-9);
    EXPECT_NEAR(uv[1], expected.y(), 1e-9);
  }
}

// Rendered views of a board through the shipped camera's lens (k1, k2, k3 and tangential terms):
// the solve finds the true parameters within 4σ (over seeds 1–8 the errors in σ spread as a unit
// normal: largest 2.5 of 72), agrees with OpenCV's own
// calibrateCamera on the same detections well inside one, and its σ agree with OpenCV's.
TEST(Intrinsics, RenderedViewsGiveBackTheTrueCameraAndAgreeWithOpenCv) {
  const vision::CameraModel truth = testing::shipped_kinect();
  const std::vector<sim::BoardView> views = render_board_views(truth, kBoard, 20, 11);
  const std::vector<ViewDetections> detections = detect_all(views);
  IntrinsicsOptions options;
  options.model = DistortionModel::kPinholeRadtanK3;
  const IntrinsicsResult r = calibrate_intrinsics(detections, truth.width, truth.height, options);
  // Rendered views have no outliers; a view the detector misses (seen at some seeds) is listed.
  for (const ViewFit& v : r.views) {
    EXPECT_TRUE(v.used || v.rejected == "target not found") << v.name << ": " << v.rejected;
  }
  EXPECT_GE(r.used_views, 18);
  EXPECT_LT(r.rms_px, 0.15);   // corner noise of a sharp rendering: a tenth of a pixel
  const std::array<double, 10> solved = params(r.camera);
  const std::array<double, 10> true_params = params(truth);
  for (std::size_t j = 0; j < 9; ++j) {
    EXPECT_GT(r.sigma[j], 0.0) << kIntrinsicNames[j];
    // 4σ: a test of nine parameters at 3σ would fail one run in forty by chance alone.
    EXPECT_NEAR(solved[j], true_params[j], 4.0 * r.sigma[j]) << kIntrinsicNames[j];
  }

  const testing::OpenCvViews cv_views = testing::opencv_views(detections);
  cv::Mat K;
  cv::Mat D;
  std::vector<cv::Mat> rvecs;
  std::vector<cv::Mat> tvecs;
  cv::Mat std_intrinsics;
  cv::Mat std_extrinsics;
  cv::Mat per_view;
  const double cv_rms =
      cv::calibrateCamera(cv_views.object, cv_views.image, cv::Size(truth.width, truth.height), K, D, rvecs, tvecs, std_intrinsics,
                          std_extrinsics, per_view, 0,
                          cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 200, 1e-12));
  const std::array<double, 10> cv_params = {K.at<double>(0, 0), K.at<double>(1, 1), K.at<double>(0, 2),
                                           K.at<double>(1, 2), D.at<double>(0),    D.at<double>(1),
                                           D.at<double>(2),    D.at<double>(3),    D.at<double>(4)};
  // OpenCV reports the RMS over coordinates' pairs as we do: the same minimum of the same cost.
  EXPECT_NEAR(r.rms_px, cv_rms, 0.01 * cv_rms);
  // OpenCV scales (JᵀJ)⁻¹ by Σr² / (points − parameters); the residuals' variance has
  // (coordinates − parameters) degrees of freedom, twice the points. Rescaled, the two σ are the
  // same matrix's diagonal.
  const double n = r.points;
  const double p = 9 + 6 * r.used_views;
  const double dof_scale = std::sqrt((n - p) / (2.0 * n - p));
  for (std::size_t j = 0; j < 9; ++j) {
    // Both minimise one cost; they differ by where each stops (float input points to OpenCV),
    // far inside one standard deviation.
    EXPECT_NEAR(solved[j], cv_params[j], 0.1 * r.sigma[j]) << kIntrinsicNames[j];
    const double cv_sigma = std_intrinsics.at<double>(static_cast<int>(j)) * dof_scale;
    EXPECT_NEAR(r.sigma[j], cv_sigma, 0.02 * cv_sigma) << kIntrinsicNames[j];
  }
}

TEST(Intrinsics, ACorruptedViewIsRejectedAndTheRestSolved) {
  const vision::CameraModel truth = testing::shipped_kinect();
  std::vector<ViewDetections> detections = detect_all(render_board_views(truth, kBoard, 12, 5));
  // One view's corners shifted as a mismatched or motion-blurred frame would be.
  for (std::size_t k = 0; k < detections[4].pixels.size(); ++k) {
    detections[4].pixels[k] += core::Vector2(3.0 * std::sin(0.7 * k), 3.0 * std::cos(1.3 * k));
  }
  IntrinsicsOptions options;
  options.model = DistortionModel::kPinholeRadtanK3;
  const IntrinsicsResult r = calibrate_intrinsics(detections, truth.width, truth.height, options);
  EXPECT_FALSE(r.views[4].used);
  EXPECT_NE(r.views[4].rejected.find("outlier"), std::string::npos) << r.views[4].rejected;
  EXPECT_EQ(r.used_views, 11);
  EXPECT_LT(r.rms_px, 0.15);
  EXPECT_NEAR(r.camera.fx, truth.fx, 4.0 * r.sigma[0]);
}

TEST(Intrinsics, CoverageAndTiltAreReported) {
  const vision::CameraModel truth = testing::shipped_kinect();
  const IntrinsicsResult r =
      calibrate_intrinsics(detect_all(render_board_views(truth, kBoard, 8, 3)), truth.width, truth.height, {});
  int total = 0;
  for (int n : r.coverage) {
    total += n;
  }
  EXPECT_EQ(total, r.points);
  EXPECT_EQ(r.points, 8 * 54);
  EXPECT_GT(r.coverage_fraction, 0.0);
  EXPECT_LE(r.coverage_fraction, 1.0);
  EXPECT_GE(r.tilt_min_deg, 10.0);  // rendered at 15–40°
  EXPECT_LE(r.tilt_max_deg, 45.0);
  EXPECT_EQ(r.sigma[8], 0.0);  // k3 held by pinhole-radtan
  EXPECT_EQ(r.camera.k3, 0.0);
}

TEST(Intrinsics, BadInputNamesWhatCannotBeDetermined) {
  const vision::CameraModel truth = testing::shipped_kinect();
  std::vector<ViewDetections> detections = detect_all(render_board_views(truth, kBoard, 6, 9));
  // Too few views with the target found.
  std::vector<ViewDetections> few = detections;
  few[1].pixels.clear();
  few[1].points.clear();
  few[3].pixels.clear();
  few[3].points.clear();
  try {
    calibrate_intrinsics(few, truth.width, truth.height, {});
    FAIL() << "four views solved";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("found in 4 of 6 views"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("view1, view3"), std::string::npos) << e.what();
  }
  // Every view face-on: the focal length trades against the distance.
  vision::SimulatedCamera sim(truth, kBoard, {}, 1);
  std::vector<ViewDetections> face_on;
  for (int i = 0; i < 6; ++i) {
    core::Isometry3 T = core::Isometry3::Identity();
    T.translation() = core::Vector3(0.03 * (i % 3) - 0.03, 0.02 * (i / 3) - 0.01, 0.5 + 0.05 * i);
    face_on.push_back(detect_chessboard(sim.render(T, 0.0)->image, kBoard, "face" + std::to_string(i)));
    ASSERT_EQ(face_on.back().pixels.size(), 54u);
  }
  EXPECT_THROW(
      {
        try {
          calibrate_intrinsics(face_on, truth.width, truth.height, {});
        } catch (const InputError& e) {
          EXPECT_NE(std::string(e.what()).find("face-on"), std::string::npos) << e.what();
          throw;
        }
      },
      InputError);
  // The board at one orientation in every view, only moved about: parallel views.
  std::vector<ViewDetections> parallel;
  const core::Matrix3 R = Eigen::AngleAxisd(core::deg_to_rad(27.0), core::Vector3(0.6, 0.8, 0.0)).toRotationMatrix();
  for (int i = 0; i < 8; ++i) {
    core::Isometry3 T = core::Isometry3::Identity();
    T.linear() = R;
    T.translation() = core::Vector3(0.04 * (i % 4) - 0.06, 0.04 * (i / 4) - 0.02, 0.55 + 0.04 * i);
    parallel.push_back(detect_chessboard(sim.render(T, 0.0)->image, kBoard, "parallel" + std::to_string(i)));
    ASSERT_EQ(parallel.back().pixels.size(), 54u) << i;
  }
  try {
    calibrate_intrinsics(parallel, truth.width, truth.height, {});
    FAIL() << "parallel views solved";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("parallel"), std::string::npos) << e.what();
  }
  // A blank image: no board.
  vision::Image blank;
  blank.width = truth.width;
  blank.height = truth.height;
  blank.channels = 1;
  blank.data.assign(static_cast<std::size_t>(blank.width * blank.height), 128);
  EXPECT_TRUE(detect_chessboard(blank, kBoard, "blank").pixels.empty());
  // Unknown model names.
  EXPECT_THROW(parse_distortion_model("fisheye-ish"), InputError);
  EXPECT_EQ(parse_distortion_model("fisheye"), DistortionModel::kFisheye);
}

}  // namespace
}  // namespace exoservo::calibration

namespace exoservo::calibration {
namespace {

// The same through a printed tag grid (its corners from the tag detector): the true camera within
// 4σ for the focal lengths, the principal point and k1. Over seeds 1–6 those stay within 2.3σ,
// the detected corners' mean error is 0.003 px, but cy sits 1.4–2.3σ and p1 2.1–3.2σ low: the
// four corners of a tag share their refinement's error, which the covariance (independent
// corners) does not count, so its σ for these two is optimistic by about half. p1 is not checked.
TEST(Intrinsics, RenderedTagGridViewsGiveBackTheTrueCamera) {
  const vision::CameraModel truth = testing::shipped_kinect();
  vision::TagGrid grid;
  grid.cols = 6;
  grid.rows = 4;
  grid.tag_size = 0.04;
  grid.spacing = 0.01;
  std::vector<ViewDetections> detections;
  int i = 0;
  for (const sim::BoardView& v : sim::render_grid_views(truth, grid, 16, 4)) {
    detections.push_back(detect_tag_grid(v.image, grid, "view" + std::to_string(i++)));
    EXPECT_GE(detections.back().pixels.size(), 4u * 4u) << i;  // at least four of the 24 tags in every view
  }
  IntrinsicsOptions options;
  options.model = DistortionModel::kPinholeRadtanK3;
  const IntrinsicsResult r = calibrate_intrinsics(detections, truth.width, truth.height, options);
  EXPECT_EQ(r.used_views, 16);
  EXPECT_LT(r.rms_px, 0.3);
  const std::array<double, 10> solved = params(r.camera);
  const std::array<double, 10> true_params = params(truth);
  for (std::size_t j = 0; j < 5; ++j) {
    EXPECT_NEAR(solved[j], true_params[j], 4.0 * r.sigma[j]) << kIntrinsicNames[j];
  }
}

}  // namespace
}  // namespace exoservo::calibration

namespace exoservo::calibration {
namespace {

// The projection template's fisheye branch is the camera model's fisheye.
TEST(Intrinsics, TheSolvedFisheyeProjectionIsTheCameraModels) {
  const vision::CameraModel camera = testing::fisheye_camera();
  const std::array<double, 10> k = lens_parameters(camera);
  const double pose[6] = {0.3, -0.2, 0.1, 0.05, -0.03, 0.4};
  core::Isometry3 T = core::Isometry3::Identity();
  T.linear() = Eigen::AngleAxisd(core::Vector3(0.3, -0.2, 0.1).norm(), core::Vector3(0.3, -0.2, 0.1).normalized())
                   .toRotationMatrix();
  T.translation() = core::Vector3(0.05, -0.03, 0.4);
  for (const core::Vector3& X : kBoard.corners()) {
    const double x[3] = {X.x(), X.y(), X.z()};
    double uv[2];
    project_lens(k.data(), pose, x, /*fisheye=*/true, uv);
    const core::Vector2 expected = camera.project(T * X);
    EXPECT_NEAR(uv[0], expected.x(), 1e-9);
    EXPECT_NEAR(uv[1], expected.y(), 1e-9);
  }
}

// Rendered views through a fisheye lens: `--model fisheye` gives back its parameters within 4σ and
// agrees with OpenCV's cv::fisheye::calibrate on the same detections within a fifth of a σ.
TEST(Intrinsics, RenderedFisheyeViewsGiveBackTheTrueLensAndAgreeWithOpenCv) {
  const vision::CameraModel truth = testing::fisheye_camera();
  // A board of 40 mm squares: through a 120° lens at 0.45–0.85 m the 25 mm one is too small to
  // find in half the views.
  const vision::Chessboard board{9, 6, 0.04};
  std::vector<ViewDetections> detections;
  int i = 0;
  for (const sim::BoardView& v : render_board_views(truth, board, 20, 7)) {
    detections.push_back(detect_chessboard(v.image, board, "view" + std::to_string(i++)));
  }
  IntrinsicsOptions options;
  options.model = DistortionModel::kFisheye;
  const IntrinsicsResult r = calibrate_intrinsics(detections, truth.width, truth.height, options);
  // cv::findChessboardCorners misses boards the lens bends strongly near the image's edge (7 of
  // these 20); the others are all used.
  EXPECT_GE(r.used_views, 10);
  for (const ViewFit& v : r.views) {
    EXPECT_TRUE(v.used || v.rejected == "target not found") << v.name << ": " << v.rejected;
  }
  EXPECT_EQ(r.camera.lens, vision::Lens::kFisheye);
  EXPECT_LT(r.rms_px, 0.15);
  const std::array<double, 10> solved = lens_parameters(r.camera);
  const std::array<double, 10> true_params = lens_parameters(truth);
  for (const std::size_t j : {0u, 1u, 2u, 3u, 4u, 5u, 8u, 9u}) {
    EXPECT_GT(r.sigma[j], 0.0) << kIntrinsicNames[j];
    EXPECT_NEAR(solved[j], true_params[j], 4.0 * r.sigma[j]) << kIntrinsicNames[j];
  }
  EXPECT_EQ(r.sigma[6], 0.0);  // no tangential terms
  EXPECT_EQ(r.camera.p1, 0.0);

  const testing::OpenCvViews cv_views = testing::opencv_views(detections);
  std::vector<std::vector<cv::Point3d>> object;
  std::vector<std::vector<cv::Point2d>> image;
  for (std::size_t v = 0; v < cv_views.object.size(); ++v) {
    object.emplace_back(cv_views.object[v].begin(), cv_views.object[v].end());
    image.emplace_back(cv_views.image[v].begin(), cv_views.image[v].end());
  }
  cv::Matx33d K;
  cv::Vec4d D;
  std::vector<cv::Vec3d> rvecs;
  std::vector<cv::Vec3d> tvecs;
  const double cv_rms =
      cv::fisheye::calibrate(object, image, cv::Size(truth.width, truth.height), K, D, rvecs, tvecs,
                             cv::fisheye::CALIB_RECOMPUTE_EXTRINSIC | cv::fisheye::CALIB_FIX_SKEW,
                             cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 200, 1e-12));
  const std::array<double, 10> cv_params = {K(0, 0), K(1, 1), K(0, 2), K(1, 2), D[0], D[1], 0.0, 0.0, D[2], D[3]};
  EXPECT_NEAR(r.rms_px, cv_rms, 0.05 * cv_rms);
  for (const std::size_t j : {0u, 1u, 2u, 3u, 4u, 5u, 8u, 9u}) {
    EXPECT_NEAR(solved[j], cv_params[j], 0.2 * r.sigma[j]) << kIntrinsicNames[j];
  }
}

}  // namespace
}  // namespace exoservo::calibration
