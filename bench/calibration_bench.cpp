// Calibration speed (issue 12): the extrinsic and kinematic solve over 200 frames; the intrinsics solve against OpenCV's own calibrateCamera on the
// same detections (goal: within 1.5×), 20 rendered views of a 9×6 board through the shipped
// camera, pinhole-radtan-k3. Ours includes what calibrateCamera does not: the outlier check's
// solves and the covariance.
#include <benchmark/benchmark.h>

#include <opencv2/calib3d.hpp>

#include "exoservo/calibration/intrinsics.hpp"
#include "exoservo/sim/board_views.hpp"
#include "extrinsics_scene.hpp"
#include "opencv_views.hpp"
#include "vision_defaults.hpp"

namespace {

using namespace exoservo;

const vision::Chessboard kBoard{9, 6, 0.025};

const std::vector<calibration::ViewDetections>& detections() {
  static const std::vector<calibration::ViewDetections> d = [] {
    std::vector<calibration::ViewDetections> out;
    int i = 0;
    for (const sim::BoardView& v : sim::render_board_views(testing::shipped_kinect(), kBoard, 20, 11)) {
      out.push_back(calibration::detect_chessboard(v.image, kBoard, "view" + std::to_string(i++)));
    }
    return out;
  }();
  return d;
}

void BM_Intrinsics_exoservo(benchmark::State& state) {
  detections();  // rendered and detected once, before the timing
  calibration::IntrinsicsOptions options;
  options.model = calibration::DistortionModel::kPinholeRadtanK3;
  const vision::CameraModel camera = testing::shipped_kinect();
  for (auto _ : state) {
    benchmark::DoNotOptimize(calibration::calibrate_intrinsics(detections(), camera.width, camera.height, options));
  }
}

void BM_Intrinsics_OpenCV(benchmark::State& state) {
  const testing::OpenCvViews views = testing::opencv_views(detections());
  const vision::CameraModel camera = testing::shipped_kinect();
  for (auto _ : state) {
    cv::Mat K;
    cv::Mat D;
    std::vector<cv::Mat> rvecs;
    std::vector<cv::Mat> tvecs;
    benchmark::DoNotOptimize(
        cv::calibrateCamera(views.object, views.image, cv::Size(camera.width, camera.height), K, D, rvecs, tvecs));
  }
}

void BM_DetectChessboard(benchmark::State& state) {
  static const std::vector<sim::BoardView> views = sim::render_board_views(testing::shipped_kinect(), kBoard, 4, 5);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(calibration::detect_chessboard(views[i++ % views.size()].image, kBoard, "view"));
  }
}

// Extrinsics and kinematics over 200 frames (goal: ≤ 1 s on one core): 67 dwells of 3 frames,
// synthetic corners at 0.2 px noise (tests/support/extrinsics_scene.hpp).
void BM_ExtrinsicsAndKinematics_200Frames(benchmark::State& state) {
  const testing::ExtrinsicsScene scene;
  std::vector<calibration::ExtrinsicsFrame> frames = scene.dwells(67, 0.2, 7);
  frames.resize(200);
  calibration::ExtrinsicsOptions options;
  options.kinematics = true;
  for (auto _ : state) {
    benchmark::DoNotOptimize(calibration::calibrate_extrinsics(scene.nominal, scene.camera, scene.bundle, frames, options));
  }
}

BENCHMARK(BM_ExtrinsicsAndKinematics_200Frames)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Intrinsics_exoservo)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Intrinsics_OpenCV)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DetectChessboard)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
