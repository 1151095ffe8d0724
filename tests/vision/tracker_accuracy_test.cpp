// Accuracy on rendered frames with known truth (issue 4): a Kinect-like camera, a 6 cm tag at
// 0.8–1.5 m, tilted up to 50°, noise and blur on.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "exoservo/core/statistics.hpp"
#include "exoservo/report/metrics.hpp"
#include "exoservo/vision/camera_file.hpp"
#include "exoservo/vision/simulated_camera.hpp"
#include "exoservo/vision/tag_tracker.hpp"
#include "models.hpp"
#include "vision_defaults.hpp"

namespace exoservo::vision {
namespace {

using core::Isometry3;
using core::Vector3;

// A random tag pose in view: distance 0.8–1.5 m, within the central part of the image, tilted by
// up to 50° about a random axis in the image plane, any rotation about its own normal.
Isometry3 random_pose(std::mt19937_64& rng, const CameraModel& cam, double max_tilt_deg) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double z = 0.8 + 0.7 * u(rng);
  const double x = (u(rng) - 0.5) * 0.6 * z * cam.width / cam.fx;
  const double y = (u(rng) - 0.5) * 0.6 * z * cam.height / cam.fy;
  const double axis_angle = 2 * core::kPi * u(rng);
  const double tilt = core::deg_to_rad(max_tilt_deg) * u(rng);
  const double spin = 2 * core::kPi * u(rng);
  Isometry3 T = Isometry3::Identity();
  T.translation() = Vector3(x, y, z);
  T.linear() = (Eigen::AngleAxisd(tilt, Vector3(std::cos(axis_angle), std::sin(axis_angle), 0)) *
                Eigen::AngleAxisd(spin, Vector3::UnitZ()))
                   .toRotationMatrix();
  return T;
}

// The kinematic prediction a controller would give: the truth off by a few degrees and cm.
Isometry3 rough_prior(const Isometry3& truth, std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Isometry3 p = truth;
  p.translation() += 0.02 * Vector3(n(rng), n(rng), n(rng));
  p.linear() =
      p.linear() *
      Eigen::AngleAxisd(core::deg_to_rad(5.0), Vector3(n(rng), n(rng), n(rng)).normalized()).toRotationMatrix();
  return p;
}

struct Errors {
  std::vector<double> position_mm;
  std::vector<double> orientation_deg;
  int detected = 0;
  int frames = 0;
};

Errors measure(const TagBundle& bundle, int frames, std::uint64_t seed) {
  const CameraModel cam = testing::shipped_kinect();
  SimulatedCameraConfig config;  // noise 2, blur 0.7, distortion on
  SimulatedCamera sim(cam, bundle, config, seed);
  TagTracker tracker(cam, bundle);
  std::mt19937_64 rng(seed + 1);
  Errors e;
  for (int i = 0; i < frames; ++i) {
    const Isometry3 truth = random_pose(rng, cam, 50.0);
    const auto frame = sim.render(truth, i / 30.0);
    tracker.reset();  // independent frames: no history
    const core::PoseMeasurement m = tracker.track(*frame, rough_prior(truth, rng));
    ++e.frames;
    if (!m.valid()) {
      continue;
    }
    ++e.detected;
    e.position_mm.push_back((m.T_cam_tag.translation() - truth.translation()).norm() * 1000.0);
    e.orientation_deg.push_back(
        core::rad_to_deg(Eigen::AngleAxisd(m.T_cam_tag.linear().transpose() * truth.linear()).angle()));
  }
  return e;
}

TEST(TrackerAccuracy, SixCentimetreTagAtOneToOneAndAHalfMetres) {
  const Errors e = measure(single_tag_bundle(0, 0.06), 200, 101);
  const double p50 = core::percentile(e.position_mm, 50);
  const double p95 = core::percentile(e.position_mm, 95);
  const double r50 = core::percentile(e.orientation_deg, 50);
  std::printf(
      "6 cm tag, 0.8–1.5 m, ≤50° tilt: detected %d/%d, position median %.2f mm p95 %.2f mm, "
      "orientation median %.3f° p95 %.3f°\n",
      e.detected, e.frames, p50, p95, r50, core::percentile(e.orientation_deg, 95));
  EXPECT_GE(e.detected, 0.95 * e.frames);
  EXPECT_LE(p50, 2.0);
  EXPECT_LE(p95, 6.0);
  EXPECT_LE(r50, 0.5);
}

}  // namespace
}  // namespace exoservo::vision
