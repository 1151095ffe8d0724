// The live camera path on loopback: robot-server's camera (ServerCamera: the rendered camera of
// `sim`, JPEG-encoded, served as MJPEG by MjpegStream) read back through OpenCV's video capture
// (FFmpeg) by run's LiveCamera, which tracks each frame and posts it to the loop's mailbox.
// Checked against independent references: the frame the stream delivers against OpenCV's own
// decoding of the published bytes (libjpeg), the measured hand against the pose it was rendered at.
#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <chrono>
#include <opencv2/imgcodecs.hpp>
#include <thread>

#include "exoservo/core/clock.hpp"
#include "exoservo/core/error.hpp"
#include "exoservo/kinematics/forward_kinematics.hpp"
#include "exoservo/vision/frame_source.hpp"
#include "exoservo/vision/image.hpp"
#include "exoservo/live/live_camera.hpp"
#include "exoservo/robotsim/mjpeg_stream.hpp"
#include "exoservo/robotsim/server_camera.hpp"
#include "sim_defaults.hpp"

namespace exoservo::live {
namespace {

using robotsim::MjpegStream;
using robotsim::ServerCamera;
using robotsim::ServerCameraConfig;

// The cuff rendered at the reaching exercise's rest posture, from the shipped camera placement.
struct Scene {
  sim::SessionSetup setup = testing::session_setup("reaching", "s1", sim::CameraMode::kRendered);
  core::Vector7 q = setup.loop.task.rest();
  core::Isometry3 T_cam_tool() const {
    kinematics::Frames frames;
    kinematics::forward_kinematics(setup.loop.robot, q, frames);
    return setup.camera.T_base_cam.inverse() * frames.T_base_tool;
  }
  vision::Frame render() const {
    vision::SimulatedCamera camera(setup.camera.camera, setup.camera.bundle, setup.camera.simulated, 7);
    return *camera.render(T_cam_tool(), 0.0);
  }
};

TEST(MjpegStream, DeliversThePublishedJpegThroughOpenCvsVideoCapture) {
  const Scene scene;
  const vision::Frame frame = scene.render();
  const std::vector<std::uint8_t> jpeg = vision::encode_jpeg(frame.image, 90);
  MjpegStream stream("127.0.0.1", 0);
  // A camera streams: keep publishing while the reader connects and probes the stream.
  std::atomic<bool> stop{false};
  std::thread publisher([&] {
    while (!stop.load()) {
      stream.publish(jpeg);
      std::this_thread::sleep_for(std::chrono::milliseconds(33));
    }
  });
  const std::unique_ptr<vision::FrameSource> source = vision::open_frame_source(stream.url());
  const std::optional<vision::Frame> got = source->next();
  stop.store(true);
  publisher.join();
  ASSERT_TRUE(got.has_value());
  ASSERT_EQ(got->image.width, frame.image.width);
  ASSERT_EQ(got->image.height, frame.image.height);
  // The reference: libjpeg's decoding of the same bytes. Two JPEG decoders differ only by their
  // inverse DCT's rounding (a level or two at most), so the images agree to that.
  const cv::Mat reference = cv::imdecode(jpeg, cv::IMREAD_GRAYSCALE);
  const vision::Image gray = vision::to_gray(got->image);
  int worst = 0;
  double sum = 0.0;
  for (int y = 0; y < gray.height; ++y) {
    for (int x = 0; x < gray.width; ++x) {
      const int d = std::abs(static_cast<int>(gray.row(y)[x]) - static_cast<int>(reference.at<std::uint8_t>(y, x)));
      worst = std::max(worst, d);
      sum += d;
    }
  }
  EXPECT_LE(worst, 3);
  EXPECT_LT(sum / (gray.width * gray.height), 0.5);
  EXPECT_GE(stream.sent(), 1u);
}

TEST(MjpegStream, RefusesAPortInUse) {
  const MjpegStream first("127.0.0.1", 0);
  const std::string url = first.url();
  const auto port = static_cast<std::uint16_t>(std::stoi(url.substr(url.rfind(':') + 1)));
  EXPECT_THROW(MjpegStream("127.0.0.1", port), InputError);
}

TEST(LiveCamera, MeasuresTheServedHandAndStampsItOnTheSessionClock) {
  const Scene scene;
  ServerCameraConfig c;
  c.true_model = scene.setup.loop.robot;
  c.camera = scene.setup.camera.camera;
  c.bundle = scene.setup.camera.bundle;
  c.simulated = scene.setup.camera.simulated;
  c.T_base_cam = scene.setup.camera.T_base_cam;
  ServerCamera server(c);
  // The robot's cycle, on the wall clock at 2 kHz, the arm still.
  std::atomic<bool> stop{false};
  std::thread cycle([&] {
    const core::SteadyClock clock;
    for (std::int64_t k = 0; !stop.load(); ++k) {
      clock.sleep_until(static_cast<double>(k) * 0.0005);
      server.tick(clock.now(), scene.q);
    }
  });
  core::MeasurementMailbox mailbox;
  LiveCamera camera(vision::open_frame_source(server.url()), server.url(),
                    {scene.setup.camera.camera, scene.setup.camera.bundle, scene.setup.camera.detector, 0.0}, mailbox);
  const core::SteadyClock session;
  camera.begin(session);
  std::vector<core::PoseMeasurement> got;
  for (int i = 0; i < 400 && got.size() < 15; ++i) {
    // As the loop does: its prediction for the tracker (which decides the planar ambiguity with it).
    mailbox.publish({session.now(), scene.T_cam_tool()});
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    core::PoseMeasurement m;
    while (mailbox.take(m)) {
      got.push_back(m);
      EXPECT_GE(m.t_capture, 0.0);
      EXPECT_LE(m.t_capture, session.now());
    }
  }
  camera.stop();
  stop.store(true);
  cycle.join();
  ASSERT_GE(got.size(), 15u);
  // The tracker's accuracy (tests/vision/tracker_accuracy_test.cpp: one 6 cm tag at 0.8–1.5 m,
  // p95 ≤ 6 mm; the cuff has several) bounds every measurement of the still hand.
  const core::Vector3 truth = scene.T_cam_tool().translation();
  for (const core::PoseMeasurement& m : got) {
    ASSERT_TRUE(m.valid()) << core::to_string(m.status);
    EXPECT_LT((m.T_cam_tag.translation() - truth).norm(), 0.006);
  }
  for (std::size_t i = 1; i < got.size(); ++i) {
    EXPECT_GT(got[i].t_capture, got[i - 1].t_capture);
  }
  const LiveCameraCounts& f = camera.counts();
  EXPECT_GE(f.measured, got.size());
  EXPECT_EQ(f.detections, f.measured);
  EXPECT_EQ(f.delay_ms.size(), f.measured);
  for (double d : f.delay_ms) {
    EXPECT_GT(d, 0.0);
  }
  EXPECT_TRUE(f.ended.empty()) << f.ended;
  EXPECT_GT(server.counts().published, 0u);
}

TEST(LiveCamera, RefusesAnotherCamerasFrames) {
  const std::string dir = ::testing::TempDir() + "/live_camera_size_" + std::to_string(getpid());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  vision::Image small;
  small.width = 320;
  small.height = 240;
  small.channels = 1;
  small.data.assign(320 * 240, 128);
  vision::save_image(dir + "/0.png", small);
  const Scene scene;
  core::MeasurementMailbox mailbox;
  try {
    LiveCamera camera(vision::open_frame_source(dir), dir,
                      {scene.setup.camera.camera, scene.setup.camera.bundle, scene.setup.camera.detector, 0.0}, mailbox);
    FAIL() << "a 320×240 camera was taken for a 640×480 one";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("320×240"), std::string::npos) << e.what();
  }
}


TEST(LiveCamera, ARecordingIsReleasedAtItsOwnTimesFromTheSessionsStart) {
  const std::string dir = ::testing::TempDir() + "/live_camera_paced_" + std::to_string(getpid());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const Scene scene;
  const vision::Frame frame = scene.render();
  std::ofstream csv(dir + "/timestamps.csv");
  csv << "file,t_s\n";
  for (int i = 0; i < 3; ++i) {
    vision::save_image(dir + "/" + std::to_string(i) + ".png", frame.image);
    csv << i << ".png," << 5.0 + 0.1 * i << "\n";  // its own clock: 5.0, 5.1, 5.2 s
  }
  csv.close();
  core::MeasurementMailbox mailbox;
  LiveCamera camera(vision::open_frame_source(dir), dir,
                    {scene.setup.camera.camera, scene.setup.camera.bundle, scene.setup.camera.detector, 0.0}, mailbox);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // nothing is read before the session
  const core::SteadyClock session;
  camera.begin(session);
  std::vector<std::pair<double, double>> got;  // capture stamp, session time taken
  for (int i = 0; i < 200 && got.size() < 3; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    core::PoseMeasurement m;
    while (mailbox.take(m)) got.emplace_back(m.t_capture, session.now());
  }
  camera.stop();
  ASSERT_EQ(got.size(), 3u);
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_NEAR(got[i].first, 0.1 * static_cast<double>(i), 1e-9);  // from the session's start
    EXPECT_GE(got[i].second, got[i].first);                         // never before its time
  }
  EXPECT_EQ(camera.counts().before_start, 0u);
  EXPECT_EQ(camera.counts().ended, "the source ended");
}

}  // namespace
}  // namespace exoservo::live
