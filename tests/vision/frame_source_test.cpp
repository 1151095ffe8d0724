#include "exoservo/vision/frame_source.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/videoio.hpp>

#include "exoservo/core/error.hpp"

namespace exoservo::vision {
namespace {

namespace fs = std::filesystem;

std::string fresh_dir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/" + name + "_" + std::to_string(getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

Image gray_image(int w, int h, std::uint8_t value) {
  return {w, h, 1, std::vector<std::uint8_t>(static_cast<std::size_t>(w * h), value)};
}

TEST(FrameSource, AFolderGivesImagesInNameOrderAtAFixedRate) {
  const std::string dir = fresh_dir("folder");
  save_image(dir + "/b.png", gray_image(32, 24, 20));
  save_image(dir + "/a.png", gray_image(32, 24, 10));
  std::ofstream(dir + "/notes.txt") << "not an image";
  auto source = open_frame_source(dir, 10.0);
  const auto first = source->next();
  const auto second = source->next();
  ASSERT_TRUE(first && second);
  EXPECT_EQ(first->image.data[0], 10);  // a.png first
  EXPECT_EQ(first->sequence, 0u);
  EXPECT_EQ(second->sequence, 1u);
  EXPECT_DOUBLE_EQ(second->t_capture, 0.1);
  EXPECT_FALSE(source->next());
}

TEST(FrameSource, AFolderIsReadInNaturalNameOrder) {
  // As a person reads them (and a dataset's <ns>.png in time order): runs of digits by value.
  const std::string dir = fresh_dir("natural");
  const std::vector<std::string> expected = {"0.png",      "33500000.png", "100000000.png", "1000000000.png",
                                             "frame2.png", "frame10.png",  "frame010b.png", "frame11.png"};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    save_image(dir + "/" + expected[i], gray_image(4, 4, static_cast<std::uint8_t>(i)));
  }
  auto source = open_frame_source(dir, 10.0);
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const auto frame = source->next();
    ASSERT_TRUE(frame);
    EXPECT_EQ(frame->image.data[0], i) << "expected " << expected[i] << " in place " << i;
  }
  EXPECT_FALSE(source->next());
}

TEST(FrameSource, AFolderTakesTimestampsFromItsCsv) {
  const std::string dir = fresh_dir("stamped");
  save_image(dir + "/0001.png", gray_image(8, 8, 1));
  save_image(dir + "/0002.png", gray_image(8, 8, 2));
  std::ofstream(dir + "/timestamps.csv") << "file,t_s\n0001.png,12.5\n0002.png,12.533\n";
  auto source = open_frame_source(dir);
  EXPECT_DOUBLE_EQ(source->next()->t_capture, 12.5);
  EXPECT_DOUBLE_EQ(source->next()->t_capture, 12.533);
  std::ofstream(dir + "/timestamps.csv") << "file,t_s\n0001.png,soon\n";
  EXPECT_THROW(open_frame_source(dir), InputError);
}

TEST(FrameSource, CorruptEmptyAndMissingInputsAreRejectedByName) {
  const std::string dir = fresh_dir("corrupt");
  std::ofstream(dir + "/broken.png") << "\x89PNG\r\n\x1a\n this is not really a png";
  auto source = open_frame_source(dir);
  try {
    source->next();
    ADD_FAILURE() << "a corrupt image was decoded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.png"), std::string::npos) << e.what();
  }
  const std::string empty = fresh_dir("empty");
  EXPECT_THROW(open_frame_source(empty), InputError);
  EXPECT_THROW(open_frame_source("/nonexistent/folder"), InputError);
  EXPECT_THROW(load_image(dir + "/broken.png"), InputError);
  std::ofstream(empty + "/zero.png");  // zero bytes
  EXPECT_THROW(load_image(empty + "/zero.png"), InputError);
}

TEST(FrameSource, AVideoFileIsReadFrameByFrame) {
  const std::string dir = fresh_dir("video");
  const std::string path = dir + "/clip.avi";
  {
    cv::VideoWriter writer(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 30.0, cv::Size(64, 48), false);
    if (!writer.isOpened()) {
      GTEST_SKIP() << "this OpenCV cannot write MJPG video";
    }
    for (int i = 0; i < 5; ++i) {
      writer.write(cv::Mat(48, 64, CV_8UC1, cv::Scalar(40 * i)));
    }
  }
  auto source = open_frame_source(path);
  int frames = 0;
  while (auto f = source->next()) {
    EXPECT_EQ(f->image.width, 64);
    EXPECT_EQ(f->sequence, static_cast<std::uint64_t>(frames));
    ++frames;
  }
  EXPECT_EQ(frames, 5);
}

TEST(FrameSource, KinectWithoutADeviceSaysSo) {
  try {
    open_frame_source("kinect");
    ADD_FAILURE() << "a Kinect was opened on a machine without one";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_TRUE(what.find("no Kinect v1 attached") != std::string::npos ||
                what.find("no Kinect support") != std::string::npos)
        << what;
  }
  EXPECT_THROW(open_frame_source("kinect:x"), InputError);
}

}  // namespace
}  // namespace exoservo::vision
