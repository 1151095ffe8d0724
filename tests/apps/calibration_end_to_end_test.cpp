// Issue 12's end-to-end calibration in simulation, through the binary as a clinic would run it
// (docs/calibration.md, docs/results.md "Calibration"): the default plant with a 2 % camera
// focal-length error; intrinsics from rendered views of a board; the plan recorded with the
// rendered camera; extrinsics and kinematics from that dataset; then `reaching` with the result.
// Heavy (about 100 s of simulated time): labelled so, and left out of the sanitizer stage, where
// calibration_test and cli_test's CliCalibrate cover the same code.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_run.hpp"
#include "exoservo/calibration/calibration_file.hpp"
#include "exoservo/vision/camera_file.hpp"
#include "sim_defaults.hpp"

namespace exoservo {
namespace {

using testing::fresh_dir;
using testing::run;
using testing::slurp;

const std::string kSession = std::string(EXOSERVO_SOURCE_DIR) + "/docs/experiments/session-camera-scale-2pct.yaml";

double true_rms_error(const std::string& run_dir) {
  return nlohmann::json::parse(slurp(run_dir + "/metrics.json"))["cartesian"]["rms_error_m"].get<double>();
}

TEST(CalibrationEndToEnd, TheTwoPercentCameraCaseIsCalibratedAway) {
  const std::string w = fresh_dir("calibration_e2e");
  const std::string board = "--pattern chessboard:9x6:0.025";
  const auto ok = [](const testing::CliRun& r) {
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return r.exit_code == 0;
  };
  ASSERT_TRUE(ok(run("calibrate render-board --config " + kSession + " " + board + " --views 20 --out " + w + "/board")));
  ASSERT_TRUE(ok(run("calibrate intrinsics " + w + "/board " + board + " --model pinhole-radtan-k3 --out " + w +
                     "/camera.yaml --quiet")));
  ASSERT_TRUE(ok(run("calibrate plan --config " + kSession + " --out " + w + "/plan.yaml")));
  ASSERT_TRUE(ok(run("sim --config " + kSession + " --exercise " + w + "/plan.yaml --controller ctc --intrinsics " + w +
                     "/camera.yaml --record " + w + "/plan-data --out " + w + "/plan-run --quiet")));
  ASSERT_TRUE(ok(run("calibrate extrinsics " + w + "/plan-data --kinematics --out " + w + "/calibration.yaml --quiet")));
  ASSERT_TRUE(ok(run("sim --config " + kSession + " --exercise reaching --out " + w + "/before --quiet")));
  // The calibration carries the lens it was solved with: --calibration alone tracks with it.
  ASSERT_TRUE(ok(run("sim --config " + kSession + " --exercise reaching --calibration " + w +
                     "/calibration.yaml --out " + w + "/after --quiet")));

  // Intrinsics: the true camera is the file's with its focal lengths 2 % longer.
  const vision::CameraModel truth = vision::load_camera(w + "/board/true_intrinsics.yaml");
  const vision::CameraModel solved = vision::load_camera(w + "/camera.yaml");
  const nlohmann::json intrinsics = nlohmann::json::parse(slurp(w + "/camera.json"));
  EXPECT_NEAR(solved.fx, truth.fx, 4.0 * intrinsics["parameters"]["fx"]["sigma"].get<double>());
  EXPECT_NEAR(solved.fy, truth.fy, 4.0 * intrinsics["parameters"]["fy"]["sigma"].get<double>());

  // The goals: T_cam_base within 1 mm and 0.1°, the lengths within 1 mm.
  const calibration::CalibrationFile c = calibration::load_calibration_file(w + "/calibration.yaml");
  // The true placement: the 2 % session's camera block is the default session's (checked here),
  // which tests/support builds in code.
  const auto camera_block = [](const std::string& text) {
    const std::size_t at = text.find("\ncamera:");
    return text.substr(at, text.find("\n\n", at) - at);
  };
  ASSERT_EQ(camera_block(slurp(kSession)), camera_block(slurp(testing::shipped_file("sim", "default"))));
  const core::Isometry3 T_base_cam_true =
      testing::session_setup("reaching", "s1", sim::CameraMode::kRendered).camera.T_base_cam;
  EXPECT_LT((c.T_base_cam.translation() - T_base_cam_true.translation()).norm(), 0.001);
  EXPECT_LT(core::rad_to_deg(Eigen::AngleAxisd(c.T_base_cam.linear() * T_base_cam_true.linear().transpose()).angle()), 0.1);
  std::istringstream truth_rows(slurp(w + "/plan-data/truth/data.csv"));
  std::string header;
  std::string first;
  std::getline(truth_rows, header);
  std::getline(truth_rows, first);
  std::vector<double> v;
  std::stringstream cells(first);
  for (std::string cell; std::getline(cells, cell, ',');) {
    v.push_back(std::stod(cell));
  }
  ASSERT_EQ(v.size(), 20u);  // t, q×7, pose×7, d_e, d_w, tool×3
  const nlohmann::json extrinsics = nlohmann::json::parse(slurp(w + "/calibration.json"));
  std::map<std::string, double> solved_lengths;
  for (const nlohmann::json& p : extrinsics["parameters"]) {
    solved_lengths[p["name"].get<std::string>()] = p["value"].get<double>();
  }
  EXPECT_NEAR(solved_lengths.at("d_e"), v[15], 0.001);
  EXPECT_NEAR(solved_lengths.at("d_w"), v[16], 0.001);
  EXPECT_LT(c.holdout_rms_px, 0.5);

  // And the exercise: 11.7 mm true error before (docs/results.md), ≤ 2.5 mm after.
  EXPECT_GT(true_rms_error(w + "/before"), 0.010);
  EXPECT_LE(true_rms_error(w + "/after"), 0.0025);
}

// A recording in which one joint moves (the elbow held at five angles for a second each, rendered
// camera): the extrinsics are refused, naming why, and nothing is written. The dwells are found on
// the encoders' readings, so the same with the joint observer's velocities in the recording (the
// shipped session's; they flicker at rest by more than the drive's filtered difference does) and
// with the drive's.
TEST(CalibrationEndToEnd, OneJointMovingIsRefusedThroughTheCommand) {
  const std::string w = fresh_dir("calibration_one_joint");
  std::filesystem::create_directories(w);
  std::ofstream(w + "/elbow-steps.yaml")
      << "name: elbow-steps\ndescription: \"the elbow alone, held at five angles\"\nspace: joint\nprofile: cubic\n"
         "max_velocity_deg_s: 25\nrepetitions: 1\ndwell_s: 1.0\nrest_deg: [30, 20, 0, 90, 0, -5, 0]\nwaypoints:\n"
         "  - {elbow: 75}\n  - {elbow: 60}\n  - {elbow: 100}\n  - {elbow: 110}\n";
  std::string session = slurp(testing::shipped_file("sim", "default"));
  const std::string on = "observer_bandwidth_hz: 8\n";  // the shipped session runs the observer
  ASSERT_NE(session.find(on), std::string::npos);
  std::ofstream(w + "/filter.yaml") << session.replace(session.find(on), on.size(), "observer_bandwidth_hz: 0\n");
  for (const std::string& config : {std::string(), " --config " + w + "/filter.yaml"}) {
    const std::string d = w + (config.empty() ? "/shipped" : "/filter");
    ASSERT_EQ(run("sim --exercise " + w + "/elbow-steps.yaml --controller ctc" + config + " --record " + d + "-data --out " +
                  d + "-run --quiet").exit_code,
              0);
    const testing::CliRun r = run("calibrate extrinsics " + d + "-data --out " + d + "-calibration.yaml --quiet");
    EXPECT_EQ(r.exit_code, 2) << config << r.err;
    EXPECT_NE(r.err.find("one axis"), std::string::npos) << config << r.err;
    EXPECT_FALSE(std::filesystem::exists(d + "-calibration.yaml"));
    EXPECT_FALSE(std::filesystem::exists(d + "-calibration.json"));
  }
}

}  // namespace
}  // namespace exoservo
