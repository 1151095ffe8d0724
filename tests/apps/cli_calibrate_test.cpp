// exoservo calibrate: render-board then intrinsics, end to end through the binary, and its
// refusals of bad input (nothing written).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "cli_run.hpp"
#include "exoservo/vision/camera_file.hpp"

namespace exoservo {
namespace {

namespace fs = std::filesystem;
using testing::fresh_dir;
using testing::run;
using testing::slurp;

const std::string kPattern = "--pattern chessboard:9x6:0.025";

TEST(CliCalibrate, RenderedViewsCalibrateToTheTrueCameraInEveryFormat) {
  const std::string dir = fresh_dir("calib_intrinsics");
  const testing::CliRun render =
      run("calibrate render-board " + kPattern + " --views 16 --seed 3 --out " + dir + "/views");
  ASSERT_EQ(render.exit_code, 0) << render.err;
  const testing::CliRun r = run("calibrate intrinsics " + dir + "/views " + kPattern +
                                " --model pinhole-radtan-k3 --out " + dir + "/cam.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("16 views used of 16 frames"), std::string::npos) << r.out;
  // Both files read back as the same camera (the readers are the ones detect, sim and replay use).
  const vision::CameraModel opencv = vision::load_camera(dir + "/cam.yaml");
  const vision::CameraModel ros = vision::load_camera(dir + "/cam.camera_info.yaml");
  EXPECT_EQ(opencv.fx, ros.fx);
  EXPECT_EQ(opencv.k3, ros.k3);
  const vision::CameraModel truth = vision::load_camera(dir + "/views/true_intrinsics.yaml");
  const nlohmann::json j = nlohmann::json::parse(slurp(dir + "/cam.json"));
  EXPECT_EQ(j["views_used"], 16);
  const double sigma_fx = j["parameters"]["fx"]["sigma"];
  const double sigma_cy = j["parameters"]["cy"]["sigma"];
  EXPECT_NEAR(opencv.fx, truth.fx, 4.0 * sigma_fx);
  EXPECT_NEAR(opencv.cy, truth.cy, 4.0 * sigma_cy);
  EXPECT_EQ(j["parameters"]["fx"]["value"].get<double>(), opencv.fx);
  EXPECT_LT(j["rms_px"].get<double>(), 0.15);
  const std::string html = slurp(dir + "/cam.report.html");
  EXPECT_NE(html.find("Residuals"), std::string::npos);
  EXPECT_EQ(html.find("nan"), std::string::npos);
  // Run again onto the same --out: refused, and the first result is untouched.
  const std::string before = slurp(dir + "/cam.yaml");
  const testing::CliRun again = run("calibrate intrinsics " + dir + "/views " + kPattern + " --out " + dir + "/cam.yaml");
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("exists"), std::string::npos) << again.err;
  EXPECT_EQ(slurp(dir + "/cam.yaml"), before);
}

TEST(CliCalibrate, BadInputIsRefusedAndNothingIsWritten) {
  const std::string dir = fresh_dir("calib_bad");
  ASSERT_EQ(run("calibrate render-board " + kPattern + " --views 4 --seed 2 --out " + dir + "/four").exit_code, 0);
  fs::create_directories(dir + "/blank");
  for (int i = 0; i < 6; ++i) {
    cv::imwrite(dir + "/blank/b" + std::to_string(i) + ".png", cv::Mat(480, 640, CV_8UC1, cv::Scalar(128)));
  }
  const struct {
    std::string args;
    std::string message;
  } cases[] = {
      {"calibrate intrinsics " + dir + "/four " + kPattern + " --out " + dir + "/o.yaml", "found in 4 of 4 views"},
      {"calibrate intrinsics " + dir + "/blank " + kPattern + " --out " + dir + "/o.yaml", "found in 0 of 6 views"},
      {"calibrate intrinsics " + dir + "/four --pattern chessboard:9by6:0.025 --out " + dir + "/o.yaml",
       "chessboard:COLSxROWS:SQUARE_M"},
      {"calibrate intrinsics " + dir + "/four --pattern chessboard:2x6:0.025 --out " + dir + "/o.yaml", "3×3"},
      {"calibrate intrinsics " + dir + "/four --pattern chessboard:9x6:-1 --out " + dir + "/o.yaml", "square"},
      {"calibrate intrinsics " + dir + "/four " + kPattern + " --model fish-eye --out " + dir + "/o.yaml",
       "unknown camera model"},
      {"calibrate intrinsics " + dir + "/four " + kPattern + " --out " + dir + "/o.txt", "expected a .yaml"},
      {"calibrate intrinsics " + dir + "/nowhere " + kPattern + " --out " + dir + "/o.yaml", "nowhere"},
      {"calibrate render-board " + kPattern + " --views 0 --out " + dir + "/v", "--views"},
  };
  for (const auto& c : cases) {
    const testing::CliRun r = run(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(dir + "/o.yaml")) << c.args;
    EXPECT_FALSE(fs::exists(dir + "/o.camera_info.yaml")) << c.args;
    EXPECT_FALSE(fs::exists(dir + "/o.json")) << c.args;
    EXPECT_FALSE(fs::exists(dir + "/v")) << c.args;
  }
  // A corrupt image among the views names the file.
  fs::copy(dir + "/four", dir + "/corrupt");
  { std::ofstream(dir + "/corrupt/view_001.png", std::ios::trunc) << "not a png"; }
  const testing::CliRun corrupt = run("calibrate intrinsics " + dir + "/corrupt " + kPattern + " --out " + dir + "/o.yaml");
  EXPECT_EQ(corrupt.exit_code, 2);
  EXPECT_NE(corrupt.err.find("view_001.png"), std::string::npos) << corrupt.err;
  EXPECT_FALSE(fs::exists(dir + "/o.yaml"));
}

// The target, the plan and the extrinsics refuse what they cannot use, writing nothing; sim and
// replay refuse a bad calibration file naming its key.
TEST(CliCalibrate, TargetPlanExtrinsicsAndCalibrationFilesRefuseBadInput) {
  const std::string dir = fresh_dir("calib_more");
  fs::create_directories(dir);
  const testing::CliRun target = run("calibrate target --grid 4x3 --tag-size 0.03 --spacing 0.008 --out " + dir + "/grid.svg");
  ASSERT_EQ(target.exit_code, 0) << target.err;
  EXPECT_TRUE(fs::exists(dir + "/grid.yaml"));
  EXPECT_NE(slurp(dir + "/grid.svg").find("<svg"), std::string::npos);
  const std::string sample = std::string(EXOSERVO_SOURCE_DIR) + "/datasets/samples/reach-short";
  std::ofstream(dir + "/bad-calibration.yaml") << "T_base_cam: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]\ncolour: red\n";
  const struct {
    std::string args;
    std::string message;
    std::string not_written;
  } cases[] = {
      {"calibrate target --out " + dir + "/grid.svg", "exists", ""},
      {"calibrate target --grid 4by3 --out " + dir + "/g2.svg", "COLSxROWS", dir + "/g2.yaml"},
      {"calibrate target --spacing 0.001 --out " + dir + "/g3.svg", "white ring", dir + "/g3.yaml"},
      {"calibrate target --out " + dir + "/g4.png", ".svg", dir + "/g4.yaml"},
      {"calibrate plan --poses 3 --out " + dir + "/plan.yaml", "at least 6 poses", dir + "/plan.yaml"},
      {"calibrate plan --dwell-s 0 --out " + dir + "/plan.yaml", "--dwell-s", dir + "/plan.yaml"},
      {"calibrate plan --torque-fraction 0 --out " + dir + "/plan.yaml", "--torque-fraction", dir + "/plan.yaml"},
      {"calibrate plan --torque-fraction 1.5 --out " + dir + "/plan.yaml", "--torque-fraction", dir + "/plan.yaml"},
      {"calibrate plan --torque-fraction nan --out " + dir + "/plan.yaml", "--torque-fraction", dir + "/plan.yaml"},
      // So strict that no posture the camera sees is light enough: named, with the fraction.
      {"calibrate plan --torque-fraction 0.05 --out " + dir + "/plan.yaml", "torque fraction", dir + "/plan.yaml"},
      {"calibrate plan --rest-deg 1,2,3 --out " + dir + "/plan.yaml", "7 joint angles", dir + "/plan.yaml"},
      // A therapy recording, not a plan: the arm never dwells long enough at enough poses.
      {"calibrate extrinsics " + sample + " --out " + dir + "/c.yaml", "dwells", dir + "/c.yaml"},
      {"calibrate extrinsics " + dir + "/nowhere --out " + dir + "/c.yaml", "nowhere", dir + "/c.yaml"},
      {"calibrate extrinsics " + sample + " --out " + dir + "/c.txt", ".yaml", dir + "/c.txt"},
      {"sim --exercise reaching --calibration " + dir + "/bad-calibration.yaml --out " + dir + "/run", "colour", dir + "/run"},
      {"replay " + sample + " --calibration " + dir + "/bad-calibration.yaml --out " + dir + "/rep", "colour", dir + "/rep"},
      {"calibrate render-board --pattern apriltag-grid:" + dir + "/nogrid.yaml --out " + dir + "/v", "nogrid", dir + "/v"},
  };
  for (const auto& c : cases) {
    const testing::CliRun r = run(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    if (!c.not_written.empty()) {
      EXPECT_FALSE(fs::exists(c.not_written)) << c.args;
    }
  }
  // A plan that works is an exercise sim accepts (the loader is run on it before it is written).
  const testing::CliRun plan = run("calibrate plan --poses 8 --out " + dir + "/plan.yaml");
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  EXPECT_NE(slurp(dir + "/plan.yaml").find("calibration: true"), std::string::npos);
}

}  // namespace
}  // namespace exoservo
