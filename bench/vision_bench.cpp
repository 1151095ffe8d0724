// Tag detection and pose on 640×480 frames, one core (issue 4 goals: full frame ≤ 6 ms median,
// ROI tracking ≤ 2 ms median; full frame not slower than the apriltag C library plus its own
// pose on the same frames, ROI tracking at least 3× faster than that). Compare medians.
#include <apriltag/apriltag.h>
#include <apriltag/apriltag_pose.h>
#include <apriltag/tag36h11.h>
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <random>
#include <vector>

#include "exoservo/vision/camera_file.hpp"
#include "exoservo/vision/simulated_camera.hpp"
#include "exoservo/vision/tag_tracker.hpp"
#include "models.hpp"

namespace {

using namespace exoservo;
using namespace exoservo::vision;

struct Scene {
  CameraModel camera = load_camera(testing::shipped_file("cameras", "kinect-v1"));
  TagBundle tag = single_tag_bundle(0, 0.06);
  std::vector<Frame> frames;
  std::vector<core::Isometry3> poses;
  Scene() {
    SimulatedCamera sim(camera, tag, SimulatedCameraConfig{}, 7);
    std::mt19937_64 rng(8);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    while (frames.size() < 32) {
      core::Isometry3 T = core::Isometry3::Identity();
      const double z = 1.15 + 0.35 * u(rng);
      T.translation() = core::Vector3(0.25 * z * u(rng), 0.2 * z * u(rng), z);
      T.linear() = (Eigen::AngleAxisd(0.6 * u(rng), core::Vector3::UnitX()) *
                    Eigen::AngleAxisd(0.6 * u(rng), core::Vector3::UnitY()) *
                    Eigen::AngleAxisd(3.0 * u(rng), core::Vector3::UnitZ()))
                       .toRotationMatrix();
      if (auto f = sim.render(T, 0.0)) {
        frames.push_back(*f);
        poses.push_back(T);
      }
    }
  }
};

const Scene& scene() {
  static const Scene s;
  return s;
}

void BM_FullFrame_exoservo(benchmark::State& state) {
  const Scene& s = scene();
  TagTracker tracker(s.camera, s.tag);
  std::size_t i = 0;
  int found = 0;
  for (auto _ : state) {
    tracker.reset();  // no prediction: the whole frame is searched
    const core::PoseMeasurement m = tracker.track(s.frames[i]);
    found += m.tag_count > 0 ? 1 : 0;
    benchmark::DoNotOptimize(m);
    i = (i + 1) % s.frames.size();
  }
  state.counters["found"] = benchmark::Counter(found, benchmark::Counter::kAvgIterations);
}

void BM_RoiTracking_exoservo(benchmark::State& state) {
  const Scene& s = scene();
  TagTracker tracker(s.camera, s.tag);
  std::size_t i = 0;
  int in_roi = 0;
  for (auto _ : state) {
    tracker.reset();
    // The prediction a controller gives (here the truth): the tag is searched around it first.
    const core::PoseMeasurement m = tracker.track(s.frames[i], s.poses[i]);
    in_roi += m.used_roi ? 1 : 0;
    benchmark::DoNotOptimize(m);
    i = (i + 1) % s.frames.size();
  }
  state.counters["in_roi"] = benchmark::Counter(in_roi, benchmark::Counter::kAvgIterations);
}

// The apriltag C library on the same frames, same settings, plus its own pose (orthogonal
// iteration, apriltag_pose.h) for every detection.
void BM_FullFrame_apriltag_with_pose(benchmark::State& state) {
  const Scene& s = scene();
  apriltag_family_t* family = tag36h11_create();
  apriltag_detector_t* detector = apriltag_detector_create();
  apriltag_detector_add_family(detector, family);
  detector->quad_decimate = DetectorConfig{}.decimate;  // the same settings as exoservo's full-frame search
  detector->nthreads = 1;
  detector->decode_sharpening = 0.25;
  detector->refine_edges = true;
  std::size_t i = 0;
  int found = 0;
  for (auto _ : state) {
    const Frame& f = s.frames[i];
    image_u8_t im{f.image.width, f.image.height, f.image.width, const_cast<std::uint8_t*>(f.image.data.data())};
    zarray_t* detections = apriltag_detector_detect(detector, &im);
    for (int k = 0; k < zarray_size(detections); ++k) {
      apriltag_detection_t* d = nullptr;
      zarray_get(detections, k, &d);
      apriltag_detection_info_t info{d, 0.06, s.camera.fx, s.camera.fy, s.camera.cx, s.camera.cy};
      apriltag_pose_t pose;
      benchmark::DoNotOptimize(estimate_tag_pose(&info, &pose));
      // matd_destroy is not exported by Debian's libapriltag 3.3; a matd_t is one calloc'd block.
      std::free(pose.R);
      std::free(pose.t);
      ++found;
    }
    apriltag_detections_destroy(detections);
    i = (i + 1) % s.frames.size();
  }
  state.counters["found"] = benchmark::Counter(found, benchmark::Counter::kAvgIterations);
  apriltag_detector_destroy(detector);
  tag36h11_destroy(family);
}

BENCHMARK(BM_FullFrame_exoservo)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RoiTracking_exoservo)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FullFrame_apriltag_with_pose)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
