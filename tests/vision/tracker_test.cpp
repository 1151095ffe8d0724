#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>
#include <gtest/gtest.h>

#include <random>

#include "exoservo/core/statistics.hpp"
#include "exoservo/core/error.hpp"
#include "exoservo/report/metrics.hpp"
#include "exoservo/vision/camera_file.hpp"
#include "exoservo/vision/simulated_camera.hpp"
#include "exoservo/vision/tag_tracker.hpp"
#include "models.hpp"
#include "vision_defaults.hpp"

namespace exoservo::vision {
namespace {

using core::Isometry3;
using core::MeasurementStatus;
using core::Vector3;

// The cuff's dorsal face (its +z) toward the camera: the end-effector frame turned by R after a
// half turn about its x axis, so R = identity shows the middle tag face on.
Eigen::Matrix3d cuff_facing_camera(const Eigen::Matrix3d& R) {
  return R * Eigen::AngleAxisd(core::kPi, Vector3::UnitX()).toRotationMatrix();
}

double angle_deg(const Isometry3& a, const Isometry3& b) {
  return core::rad_to_deg(Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle());
}

Isometry3 pose(double x, double y, double z, const Eigen::Matrix3d& R) {
  Isometry3 T = Isometry3::Identity();
  T.translation() = Vector3(x, y, z);
  T.linear() = R;
  return T;
}

// A hand moving in front of the camera for `frames` frames at 30 Hz: a slow figure eight at
// 0.8–1.4 m, the tag swinging through facing the camera (where the planar ambiguity is worst).
Isometry3 sequence_pose(int k) {
  const double t = k / 30.0;
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.6 * std::sin(0.7 * t), Vector3::UnitY()) *
                             Eigen::AngleAxisd(0.5 * std::sin(0.45 * t + 1.0), Vector3::UnitX()) *
                             Eigen::AngleAxisd(0.3 * t, Vector3::UnitZ()))
                                .toRotationMatrix();
  return pose(0.15 * std::sin(0.3 * t), 0.08 * std::sin(0.6 * t), 1.1 + 0.3 * std::sin(0.2 * t), R);
}

TEST(Tracker, AThousandFrameTrackedSequenceHasNoAmbiguityFlip) {
  const CameraModel cam = testing::shipped_kinect();
  const TagBundle tag = single_tag_bundle(0, 0.06);
  SimulatedCamera sim(cam, tag, SimulatedCameraConfig{}, 11);
  TagTracker tracker(cam, tag);
  int valid = 0;
  int roi = 0;
  int flips = 0;
  int reported = 0;
  for (int k = 0; k < 1000; ++k) {
    const Isometry3 truth = sequence_pose(k);
    const core::PoseMeasurement m = tracker.track(*sim.render(truth, k / 30.0));  // no prior: history only
    if (m.valid()) {
      ++valid;
      roi += m.used_roi ? 1 : 0;
      if (angle_deg(m.T_cam_tag, truth) > 10.0) {
        ++flips;  // a wrong planar solution passed as valid
      }
    } else if (m.status == MeasurementStatus::kAmbiguous || m.status == MeasurementStatus::kRotationJump) {
      ++reported;
    }
  }
  std::printf("1000 frames: %d valid, %d in the ROI, %d reported ambiguous or jumping, %d silent flips\n", valid, roi,
              reported, flips);
  EXPECT_EQ(flips, 0);
  EXPECT_GE(valid, 950);
  EXPECT_GE(roi, valid - 5);  // after the first detection the region of interest finds it
}

TEST(Tracker, WithoutHistoryOrPriorAnAmbiguousPoseIsReportedNotGuessed) {
  // A small tag far away and nearly facing the camera: the two planar solutions can both explain
  // the corners. Alone, each frame must come out right or be reported ambiguous, never wrong and
  // valid; with a prior (the robot's kinematics), each must come out right.
  const CameraModel cam = testing::shipped_kinect();
  const TagBundle tag = single_tag_bundle(0, 0.035);
  SimulatedCamera sim(cam, tag, SimulatedCameraConfig{}, 12);
  TagTracker tracker(cam, tag);
  int ambiguous = 0;
  int frames = 0;
  // From 16°: below it the tilt of a 13 px tag is barely observable (foreshortening is second
  // order in the tilt), and both solutions are the same pose within noise.
  for (double tilt_deg : {16.0, 20.0, 25.0, 30.0, 35.0}) {
    for (double axis : {0.0, 1.0, 2.0, 3.0, 4.0, 5.0}) {
      const Isometry3 truth = pose(
          0.03 * std::cos(axis), 0.02, 1.4,
          Eigen::AngleAxisd(core::deg_to_rad(tilt_deg), Vector3(std::cos(axis), std::sin(axis), 0)).toRotationMatrix());
      const auto frame = sim.render(truth, 0.0);
      tracker.reset();
      const core::PoseMeasurement alone = tracker.track(*frame);
      ++frames;
      if (alone.status == MeasurementStatus::kAmbiguous) {
        ++ambiguous;
        EXPECT_GE(alone.ambiguity_ratio, 1.0);
      } else if (alone.valid()) {
        EXPECT_LT(angle_deg(alone.T_cam_tag, truth), 10.0) << "tilt " << tilt_deg << " axis " << axis;
      }  // else not found at all (a 10 px tag seen at 35°): reported, fine
      tracker.reset();
      const core::PoseMeasurement with_prior = tracker.track(*frame, truth);
      if (!with_prior.valid()) {
        continue;
      }
      // The mirror solution lies about twice the tilt away: the chosen one must be the near one.
      EXPECT_LT(angle_deg(with_prior.T_cam_tag, truth), tilt_deg) << "tilt " << tilt_deg << " axis " << axis;
    }
  }
  std::printf("%d of %d frames reported ambiguous without a prior\n", ambiguous, frames);
  EXPECT_GE(ambiguous, 3);  // the situation does arise, and is reported
}

TEST(Tracker, TheBundlePoseBeatsASingleTagPose) {
  const CameraModel cam = testing::shipped_kinect();
  const TagBundle bundle = testing::shipped_cuff();
  TagBundle one = bundle;  // the same frames, only the middle tag known
  one.tags.resize(1);
  SimulatedCamera sim(cam, bundle, SimulatedCameraConfig{}, 13);
  TagTracker with_bundle(cam, bundle);
  TagTracker with_one(cam, one);
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> bundle_mm;
  std::vector<double> one_mm;
  for (int i = 0; i < 120; ++i) {
    // The cuff facing the camera (its middle tag's z along the optical axis), turned a little.
    const Eigen::Matrix3d R =
        (Eigen::AngleAxisd(0.4 * u(rng), Vector3::UnitX()) * Eigen::AngleAxisd(0.4 * u(rng), Vector3::UnitY()) *
         Eigen::AngleAxisd(core::kPi * u(rng), Vector3::UnitZ()))
            .toRotationMatrix();
    // 0.8–1.2 m: where the cuff's 3.5 cm tags are 15–24 px wide.
    const Isometry3 truth = pose(0.15 * u(rng), 0.1 * u(rng), 1.0 + 0.2 * u(rng), cuff_facing_camera(R));
    const auto frame = sim.render(truth, i / 30.0);
    with_bundle.reset();
    with_one.reset();
    const core::PoseMeasurement b = with_bundle.track(*frame, truth);
    const core::PoseMeasurement o = with_one.track(*frame, truth);
    if (b.valid() && o.valid()) {
      bundle_mm.push_back((b.T_cam_tag.translation() - truth.translation()).norm() * 1000);
      one_mm.push_back((o.T_cam_tag.translation() - truth.translation()).norm() * 1000);
    }
  }
  ASSERT_GE(bundle_mm.size(), 100u);
  const double b50 = core::percentile(bundle_mm, 50);
  const double o50 = core::percentile(one_mm, 50);
  std::printf("hand-cuff bundle: median %.2f mm, p95 %.2f mm; its middle tag alone: median %.2f mm, p95 %.2f mm\n", b50,
              core::percentile(bundle_mm, 95), o50, core::percentile(one_mm, 95));
  EXPECT_LT(b50, 0.75 * o50);
  EXPECT_LT(core::percentile(bundle_mm, 95), core::percentile(one_mm, 95));
}

TEST(Tracker, APartlyOccludedBundleIsStillMeasured) {
  const CameraModel cam = testing::shipped_kinect();
  SimulatedCameraConfig config;
  config.occlusion_probability = 1.0;
  config.occlusion_max_fraction = 1.0;
  SimulatedCamera sim(cam, testing::shipped_cuff(), config, 15);
  TagTracker tracker(cam, testing::shipped_cuff());
  int valid = 0;
  int fewer = 0;
  for (int i = 0; i < 40; ++i) {
    // Turned 30° about the hand's axis: tags 0 and 1 both face the camera obliquely.
    const Isometry3 truth = pose(
        0.0, 0.0, 1.0,
        cuff_facing_camera(Eigen::AngleAxisd(core::deg_to_rad(30) + 0.01 * i, Vector3::UnitX()).toRotationMatrix()));
    tracker.reset();
    const core::PoseMeasurement m = tracker.track(*sim.render(truth, i / 30.0), truth);
    if (m.valid()) {
      ++valid;
      EXPECT_LT((m.T_cam_tag.translation() - truth.translation()).norm(), 0.01);
      fewer += m.tag_count < 3 ? 1 : 0;
    }
  }
  EXPECT_GE(valid, 36);
  EXPECT_GE(fewer, 5);  // the occlusion did hide tags
}

TEST(Tracker, MalformedFramesNeverReachTheDetector) {
  TagTracker tracker(testing::shipped_kinect(), testing::shipped_cuff());
  Frame empty;
  EXPECT_EQ(tracker.track(empty).status, MeasurementStatus::kBadFrame);
  Frame two_channels;
  two_channels.image = {640, 480, 2, std::vector<std::uint8_t>(640 * 480 * 2, 0)};
  EXPECT_EQ(tracker.track(two_channels).status, MeasurementStatus::kBadFrame);
  Frame short_buffer;
  short_buffer.image = {640, 480, 1, std::vector<std::uint8_t>(100, 0)};
  EXPECT_EQ(tracker.track(short_buffer).status, MeasurementStatus::kBadFrame);
  Frame wrong_size;
  wrong_size.image = {320, 240, 1, std::vector<std::uint8_t>(320 * 240, 0)};
  EXPECT_EQ(tracker.track(wrong_size).status, MeasurementStatus::kBadFrame);
  Frame blank;
  blank.image = {640, 480, 3, std::vector<std::uint8_t>(640 * 480 * 3, 128)};
  EXPECT_EQ(tracker.track(blank).status, MeasurementStatus::kNoTags);
}

TEST(Tracker, DecisionMarginMatchesApriltagsOwn) {
  const CameraModel cam = testing::shipped_kinect();
  const TagBundle tag = single_tag_bundle(0, 0.06);
  SimulatedCamera sim(cam, tag, SimulatedCameraConfig{}, 16);
  TagTracker tracker(cam, tag);
  apriltag_family_t* family = tag36h11_create();
  apriltag_detector_t* detector = apriltag_detector_create();
  apriltag_detector_add_family(detector, family);
  std::vector<double> relative;
  for (int i = 0; i < 30; ++i) {
    const Isometry3 truth = sequence_pose(37 * i);
    const auto frame = sim.render(truth, 0.0);
    tracker.reset();
    const core::PoseMeasurement m = tracker.track(*frame, truth);
    image_u8_t im{frame->image.width, frame->image.height, frame->image.width,
                  const_cast<std::uint8_t*>(frame->image.data.data())};
    zarray_t* detections = apriltag_detector_detect(detector, &im);
    if (m.tag_count == 1 && zarray_size(detections) == 1) {
      apriltag_detection_t* d = nullptr;
      zarray_get(detections, 0, &d);
      relative.push_back(std::abs(m.tags[0].decision_margin - static_cast<double>(d->decision_margin)) /
                         static_cast<double>(d->decision_margin));
    }
    apriltag_detections_destroy(detections);
  }
  apriltag_detector_destroy(detector);
  tag36h11_destroy(family);
  ASSERT_GE(relative.size(), 25u);
  EXPECT_LT(core::percentile(relative, 50), 0.2);
}

TEST(Tracker, BundleFilesAreValidated) {
  const auto error = [](const std::string& text) {
    try {
      load_bundle(testing::write_temp_file("bundle", text));
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string tag0 = "  - {id: 0, size_m: 0.04, T_ee_tag: {translation_m: [0, 0, 0], rpy_deg: [0, 0, 0]}}\n";
  EXPECT_EQ(error("name: b\nfamily: 36h11\ntags:\n" + tag0).find("accepted"), 0u);
  EXPECT_NE(error("name: b\nfamily: 36h11\ntags:\n" + tag0 + tag0).find("tags[1].id: duplicate tag id"),
            std::string::npos);
  EXPECT_NE(error("name: b\nfamily: 99h1\ntags:\n" + tag0).find("unknown tag family"), std::string::npos);
  EXPECT_NE(error("name: b\nfamily: 36h11\ntags:\n  - {id: 0, size_m: -0.04, T_ee_tag: {translation_m: [0, 0, 0], "
                  "rpy_deg: [0, 0, 0]}}\n")
                .find("tags[0].size_m: out of range"),
            std::string::npos);
  const TagBundle shipped = testing::shipped_cuff();
  ASSERT_EQ(shipped.tags.size(), 3u);
  // Every tag of the cuff lies on the sleeve and faces out: its z (into the tag) points at the
  // hand's axis, x of the end-effector frame.
  for (const BundleTag& t : shipped.tags) {
    const Vector3 p = t.T_ee_tag.translation();
    const Vector3 to_axis = -Vector3(0, p.y(), p.z()).normalized();
    EXPECT_GT(t.T_ee_tag.linear().col(2).dot(to_axis), 0.999) << "tag " << t.id;
    EXPECT_NEAR(std::abs(t.T_ee_tag.linear().col(2).dot(Vector3::UnitX())), 0.0, 1e-9) << "tag " << t.id;
  }
}

}  // namespace
}  // namespace exoservo::vision
