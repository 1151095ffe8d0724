#include "exoservo/vision/simulated_camera.hpp"

#include <gtest/gtest.h>

#include "exoservo/vision/camera_file.hpp"
#include "models.hpp"

namespace exoservo::vision {
namespace {

using core::Isometry3;

Isometry3 facing(double z) {
  Isometry3 T = Isometry3::Identity();
  T.translation() = core::Vector3(0.02, -0.01, z);
  return T;
}

TEST(SimulatedCamera, TheSameSeedRendersTheSameFrames) {
  const CameraModel cam = load_camera(testing::shipped_file("cameras", "kinect-v1"));
  const TagBundle bundle = single_tag_bundle(3, 0.06);
  SimulatedCamera a(cam, bundle, SimulatedCameraConfig{}, 21);
  SimulatedCamera b(cam, bundle, SimulatedCameraConfig{}, 21);
  SimulatedCamera c(cam, bundle, SimulatedCameraConfig{}, 22);
  const auto fa = a.render(facing(1.0), 0.0);
  const auto fb = b.render(facing(1.0), 0.0);
  const auto fc = c.render(facing(1.0), 0.0);
  ASSERT_TRUE(fa && fb && fc);
  EXPECT_EQ(fa->image.data, fb->image.data);
  EXPECT_NE(fa->image.data, fc->image.data);
  EXPECT_EQ(fa->image.width, 640);
  EXPECT_EQ(fa->image.height, 480);
}

TEST(SimulatedCamera, TheTagAppearsWhereTheCameraModelProjectsIt) {
  const CameraModel cam = load_camera(testing::shipped_file("cameras", "kinect-v1"));
  SimulatedCameraConfig config;
  config.noise_std = 0;
  config.blur_sigma_px = 0;
  SimulatedCamera sim(cam, single_tag_bundle(0, 0.06), config, 1);
  const auto f = sim.render(facing(0.8), 0.0);
  // Centre of the tag: inside the black border; a cell beyond the border: the white ring.
  const core::Vector2 centre = cam.project(facing(0.8).translation());
  const core::Vector2 border = cam.project(facing(0.8) * core::Vector3(0.0, -0.03 + 0.0025, 0.0));
  const core::Vector2 ring = cam.project(facing(0.8) * core::Vector3(0.0, -0.03 - 0.0025, 0.0));
  const auto at = [&](const core::Vector2& p) {
    return f->image
        .data[static_cast<std::size_t>(std::lround(p.y())) * 640 + static_cast<std::size_t>(std::lround(p.x()))];
  };
  EXPECT_LT(at(border), 60);  // black
  EXPECT_GT(at(ring), 190);   // white
  (void)centre;
}

TEST(SimulatedCamera, DropsFramesAtTheConfiguredRate) {
  const CameraModel cam = load_camera(testing::shipped_file("cameras", "kinect-v1"));
  SimulatedCameraConfig config;
  config.drop_probability = 0.3;
  SimulatedCamera sim(cam, single_tag_bundle(0, 0.06), config, 2);
  int dropped = 0;
  for (int i = 0; i < 1000; ++i) {
    dropped += sim.ideal(facing(1.0), i / 30.0).status == core::MeasurementStatus::kDropped ? 1 : 0;
  }
  EXPECT_NEAR(dropped, 300, 50);
}

TEST(SimulatedCamera, IdealModeIsTheTruthPlusTheConfiguredNoise) {
  const CameraModel cam = load_camera(testing::shipped_file("cameras", "kinect-v1"));
  SimulatedCameraConfig config;
  config.ideal_position_std_m = 0.002;
  config.drop_probability = 0.0;
  SimulatedCamera sim(cam, single_tag_bundle(0, 0.06), config, 3);
  double sum_sq = 0;
  for (int i = 0; i < 2000; ++i) {
    const core::PoseMeasurement m = sim.ideal(facing(1.0), i / 30.0);
    ASSERT_TRUE(m.valid());
    sum_sq += (m.T_cam_tag.translation() - facing(1.0).translation()).squaredNorm();
  }
  EXPECT_NEAR(std::sqrt(sum_sq / 2000 / 3), 0.002, 0.0002);
}

}  // namespace
}  // namespace exoservo::vision
