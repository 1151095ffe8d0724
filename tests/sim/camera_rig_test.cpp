#include "exoservo/sim/camera_rig.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "exoservo/core/error.hpp"
#include "exoservo/vision/camera_file.hpp"
#include "models.hpp"

namespace exoservo::sim {
namespace {

using core::Isometry3;
using core::Vector3;

CameraRigConfig rig(CameraMode mode) {
  CameraRigConfig c;
  c.mode = mode;
  c.camera = vision::load_camera(testing::shipped_file("cameras", "kinect-v1"));
  c.bundle = vision::load_bundle(testing::shipped_file("bundles", "hand-cuff"));
  c.simulated.drop_probability = 0.0;
  c.T_base_cam = vision::look_at(Vector3(0.0, 0.0, -1.0), Vector3::Zero(), Vector3::UnitX());
  return c;
}

// The cuff at the base origin, its dorsal face (+z of the end effector) toward the camera above,
// turned 30° about the hand's axis so two of its tags face the camera at 30°.
Isometry3 hand() {
  Isometry3 T = Isometry3::Identity();
  T.linear() =
      (Eigen::AngleAxisd(core::kPi, Vector3::UnitY()) * Eigen::AngleAxisd(core::deg_to_rad(30), Vector3::UnitX()))
          .toRotationMatrix();
  return T;
}

TEST(CameraRig, LookAtPutsTheTargetOnTheOpticalAxisWithTheRequestedUp) {
  const Isometry3 T = vision::look_at(Vector3(1, 2, 3), Vector3(1, 2, 5), Vector3::UnitX());
  EXPECT_TRUE(T.linear().isUnitary(1e-12));
  EXPECT_NEAR(T.linear().determinant(), 1.0, 1e-12);
  EXPECT_LT((T.linear().col(2) - Vector3::UnitZ()).norm(), 1e-12);  // looks along +z
  EXPECT_LT((T.linear().col(1) + Vector3::UnitX()).norm(), 1e-12);  // image down = −up
  EXPECT_THROW(vision::look_at(Vector3::Zero(), Vector3::UnitX(), Vector3::UnitX()), InputError);
}

TEST(CameraRig, FramesComeAtTheCameraRateAndArriveAfterTheLatency) {
  CameraRig camera(rig(CameraMode::kIdeal), 1);
  core::MeasurementMailbox mailbox;
  const double dt = 0.0005;
  int arrivals = 0;
  core::PoseMeasurement taken;
  for (int k = 0; k <= 2000; ++k) {  // one second
    const double t = k * dt;
    camera.deliver(t, mailbox);
    camera.capture(t, hand());
    if (const auto* m = mailbox.take(taken) ? &taken : nullptr) {
      ++arrivals;
      EXPECT_NEAR(t - m->t_capture, 0.075, dt);  // Kinect latency of the default config
      EXPECT_TRUE(m->valid());
      // Ideal mode: the truth (the hand seen from the camera) plus millimetre noise.
      const Isometry3 truth = camera.config().T_base_cam.inverse() * hand();
      EXPECT_LT((m->T_cam_tag.translation() - truth.translation()).norm(), 0.01);
    }
  }
  EXPECT_EQ(camera.frames(), 31);  // t = 0, 1/30, ..., 1 s
  EXPECT_EQ(arrivals, 28);         // the last ones are still in flight
  EXPECT_EQ(camera.latencies_ms().size(), 28u);
}

TEST(CameraRig, RenderedFramesAreTrackedFromThePlantsPose) {
  CameraRig camera(rig(CameraMode::kRendered), 2);
  core::MeasurementMailbox mailbox;  // no prior in it: the tracker searches the whole frame
  const double dt = 0.0005;
  int valid = 0;
  core::PoseMeasurement taken;
  for (int k = 0; k <= 1000; ++k) {
    const double t = k * dt;
    camera.deliver(t, mailbox);
    camera.capture(t, hand());
    if (const auto* m = mailbox.take(taken) ? &taken : nullptr; m && m->valid()) {
      ++valid;
      const Isometry3 truth = camera.config().T_base_cam.inverse() * hand();
      EXPECT_LT((m->T_cam_tag.translation() - truth.translation()).norm(), 0.01);
      EXPECT_LT(Eigen::AngleAxisd(m->T_cam_tag.linear().transpose() * truth.linear()).angle(), core::deg_to_rad(3));
    }
  }
  EXPECT_GE(valid, 12);
  EXPECT_EQ(camera.status_counts()[0], camera.detections());
}

// The camera faults of the fault matrix, on a hand moving at 0.3 m/s: a frozen view repeats the
// pose of the freeze's first frame with new timestamps; a flip reports the planar ambiguity's other
// orientation at the same position; a latency spike delivers 300 ms later than the camera's 75 ms,
// and the frames behind it wait for it (they arrive in order, as from a stalled pipeline).
TEST(CameraRig, FaultsFreezeTheViewFlipThePoseAndDelayArrivals) {
  CameraRigConfig c = rig(CameraMode::kIdeal);
  c.faults.freezes = {{0.3, 0.6}};
  c.faults.flips = {{0.7, 0.8}};
  c.faults.latency_spikes = {{0.85, 0.95}};
  CameraRig camera(c, 4);
  const auto hand_at = [](double t) {
    Isometry3 T = hand();
    T.translation() = Vector3(0.3 * t, 0.0, 0.0);
    return T;
  };
  core::MeasurementMailbox mailbox;
  const double dt = 0.0005;
  double freeze_start = -1.0;
  double last_capture = -1.0, last_arrival = -1.0;
  int frozen = 0, flipped = 0, late = 0, normal = 0;
  core::PoseMeasurement m;
  for (int k = 0; k <= 3000; ++k) {
    const double t = k * dt;
    camera.deliver(t, mailbox);
    camera.capture(t, hand_at(t));
    while (mailbox.take(m)) {  // two may arrive in one tick (a late one and its successor)
      ASSERT_TRUE(m.valid());
      const double tc = m.t_capture;
      const Isometry3 truth = c.T_base_cam.inverse() * hand_at(tc);
      const double angle = Eigen::AngleAxisd(m.T_cam_tag.linear().transpose() * truth.linear()).angle();
      const bool in_spike = tc >= 0.85 && tc < 0.95;
      EXPECT_GT(tc, last_capture);  // in order
      last_capture = tc;
      last_arrival = std::max(tc + (in_spike ? 0.375 : 0.075), last_arrival);
      EXPECT_NEAR(t, last_arrival, dt) << tc;
      late += in_spike ? 1 : 0;
      if (tc >= 0.3 && tc < 0.6) {
        if (freeze_start < 0.0) freeze_start = tc;  // the first frame of the freeze
        const Isometry3 held = c.T_base_cam.inverse() * hand_at(freeze_start);
        EXPECT_LT((m.T_cam_tag.translation() - held.translation()).norm(), 0.01) << tc;
        if (tc - freeze_start > 0.1) {  // 30 mm from the frozen view by now
          EXPECT_GT((m.T_cam_tag.translation() - truth.translation()).norm(), 0.02) << tc;
        }
        ++frozen;
      } else if (tc >= 0.7 && tc < 0.8) {
        EXPECT_LT((m.T_cam_tag.translation() - truth.translation()).norm(), 0.01) << tc;  // same position
        EXPECT_GT(angle, core::deg_to_rad(10)) << tc;  // the tags face the camera at 30°: mirrored by 60°
        ++flipped;
      } else {
        EXPECT_LT((m.T_cam_tag.translation() - truth.translation()).norm(), 0.01) << tc;
        EXPECT_LT(angle, core::deg_to_rad(3)) << tc;
        ++normal;
      }
    }
  }
  EXPECT_EQ(frozen, 9);   // frames at 9/30 … 17/30 s
  EXPECT_EQ(flipped, 3);  // 21/30, 22/30, 23/30
  EXPECT_EQ(late, 3);     // 26/30, 27/30, 28/30
  EXPECT_GT(normal, 20);
}

// A focal-length error: the camera's true focal lengths 5 % longer than the file's. In a pinhole
// camera the image of (X, Y, Z) under f is the image of (X, Y, Z f'/f) under f', so read with the
// file's f' a tag of known size is seen at its true X and Y and at f'/f of its depth: the measured
// z scales, x and y do not (an isotropic scale would move this off-axis hand 8.6 mm sideways). The
// rendered camera shows it: its bias's change from the true focal length (which removes the
// tracker's own, +3.5 mm of depth at a metre) is the pinhole's on the optical axis, to the tracker's
// spread; off it the lens's strong radial distortion (k1 = 0.26, k3 = 0.91), undone at the wrong
// scale, takes some 10 % off the depth bias (15 % bounds it). The ideal camera has no lens: its bias
// is the pinhole's.
Vector3 mean_bias(CameraMode mode, double k, const Isometry3& T_base_hand) {
  CameraRigConfig c = rig(mode);
  const vision::CameraModel file = c.camera;
  c.camera.fx *= 1.0 + k;
  c.camera.fy *= 1.0 + k;
  CameraRig camera(c, 5);
  if (mode == CameraMode::kRendered) {
    camera.use_tracker_intrinsics(file);
  } else {
    camera.set_ideal_scale(1.0 / (1.0 + k));  // what sim::run_session sets: the file's f over the true one
  }
  const Isometry3 truth = c.T_base_cam.inverse() * T_base_hand;
  core::MeasurementMailbox mailbox;
  core::PoseMeasurement m;
  Vector3 sum = Vector3::Zero();
  int n = 0;
  for (int tick = 0; tick <= 2000; ++tick) {
    const double t = tick * 0.0005;
    camera.deliver(t, mailbox);
    camera.capture(t, T_base_hand);
    while (mailbox.take(m)) {
      if (m.valid()) {
        sum += m.T_cam_tag.translation() - truth.translation();
        ++n;
      }
    }
  }
  EXPECT_GE(n, 20) << "mode " << static_cast<int>(mode) << ", k " << k;
  return sum / std::max(n, 1);
}

TEST(CameraRig, AFocalLengthErrorBiasesDepthOnlyInTheRenderedAndTheIdealCamera) {
  constexpr double k = 0.05;
  for (const Vector3& at : {Vector3(0.0, 0.0, 0.0), Vector3(0.15, 0.10, 0.0)}) {
    Isometry3 T_base_hand = hand();
    T_base_hand.translation() = at;
    const Vector3 truth = (rig(CameraMode::kIdeal).T_base_cam.inverse() * T_base_hand).translation();
    const Vector3 pinhole(0.0, 0.0, truth.z() * (1.0 / (1.0 + k) - 1.0));  // −47.6 mm at 1 m
    const double isotropic_sideways = truth.head<2>().norm() * (1.0 - 1.0 / (1.0 + k));
    const Vector3 rendered =
        mean_bias(CameraMode::kRendered, k, T_base_hand) - mean_bias(CameraMode::kRendered, 0.0, T_base_hand);
    const Vector3 ideal = mean_bias(CameraMode::kIdeal, k, T_base_hand);
    const bool on_axis = isotropic_sideways < 1e-9;
    EXPECT_NEAR(rendered.z(), pinhole.z(), on_axis ? 0.0015 : 0.15 * std::abs(pinhole.z())) << rendered.transpose();
    EXPECT_LT(rendered.head<2>().norm(), on_axis ? 0.0015 : 0.25 * isotropic_sideways) << rendered.transpose();
    EXPECT_LT((ideal - pinhole).norm(), 0.001) << ideal.transpose();  // its 1 mm noise, averaged over 28 frames
  }
}

TEST(CameraRig, LatencyJittersOverItsRangeInOrderAndTheStampsAreNoisy) {
  CameraRigConfig c = rig(CameraMode::kIdeal);
  c.simulated.latency_jitter_s = 0.015;  // 60–90 ms
  c.simulated.timestamp_noise_s = 0.002;
  CameraRig camera(c, 4);
  core::MeasurementMailbox mailbox;
  const double dt = 0.0005;
  const double period = 1.0 / c.camera.rate_hz;
  std::vector<double> stamp_errors;
  double last_stamp = -1.0;
  core::PoseMeasurement taken;
  for (int k = 0; k <= 20000; ++k) {  // ten seconds, 300 frames
    const double t = k * dt;
    camera.deliver(t, mailbox);
    camera.capture(t, hand());
    while (mailbox.take(taken)) {
      EXPECT_GT(taken.t_capture, last_stamp) << "in order";
      last_stamp = taken.t_capture;
      // The frame was exposed at the first tick at or after its slot n·period.
      const double slot = std::round(taken.t_capture / period) * period;
      const double exposed = std::ceil(slot / dt - 1e-6) * dt;
      stamp_errors.push_back(taken.t_capture - exposed);
    }
  }
  const std::vector<double>& latencies = camera.latencies_ms();
  ASSERT_GE(latencies.size(), 290u);
  const auto [low, high] = std::minmax_element(latencies.begin(), latencies.end());
  EXPECT_GE(*low, 60.0 - 1e-9);
  EXPECT_LE(*high, 90.0 + 0.5 + 1e-9);  // arrival at the first tick after it
  EXPECT_LT(*low, 62.0);                // and the whole range is used
  EXPECT_GT(*high, 88.0);
  const auto spread = [](const std::vector<double>& v) {
    double mean = 0.0;
    for (double x : v) {
      mean += x / static_cast<double>(v.size());
    }
    double var = 0.0;
    for (double x : v) {
      var += (x - mean) * (x - mean) / static_cast<double>(v.size() - 1);
    }
    return std::pair{mean, std::sqrt(var)};
  };
  // A uniform ±15 ms has a standard deviation of 30/√12 = 8.7 ms; over 300 frames its estimate
  // varies by about 3 %; the tick's half-millisecond rounding adds little.
  EXPECT_NEAR(spread(latencies).second, 30.0 / std::sqrt(12.0), 0.15 * 8.7);
  // Stamps: unbiased, 2 ms standard deviation (its estimate: 4 % over 300 frames).
  const auto [bias, noise] = spread(stamp_errors);
  EXPECT_NEAR(bias, 0.0, 4.0 * 0.002 / std::sqrt(300.0));
  EXPECT_NEAR(noise, 0.002, 0.15 * 0.002);
}

TEST(CameraRig, OffMeansNoFrames) {
  CameraRig camera(rig(CameraMode::kOff), 3);
  core::MeasurementMailbox mailbox;
  camera.capture(0.0, hand());
  camera.deliver(1.0, mailbox);
  EXPECT_EQ(camera.frames(), 0);
  core::PoseMeasurement m;
  EXPECT_FALSE(mailbox.take(m));
}

}  // namespace
}  // namespace exoservo::sim
