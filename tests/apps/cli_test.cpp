// The exoservo binary, run as a user runs it: output, JSON and exit codes.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "exoservo/kinematics/dynamics.hpp"
#include "exoservo/kinematics/jacobian.hpp"
#include "exoservo/vision/camera_file.hpp"
#include "exoservo/vision/image.hpp"
#include "exoservo/vision/simulated_camera.hpp"
#include "cli_run.hpp"
#include "models.hpp"

namespace exoservo {
namespace {

using testing::CliRun;
using testing::fresh_dir;
using testing::run;
using testing::slurp;

TEST(Cli, VersionAndHelpSucceed) {
  const CliRun version = run("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_EQ(version.out.rfind("exoservo 0.", 0), 0u) << version.out;
  const CliRun help = run("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("model"), std::string::npos);
  EXPECT_NE(help.out.find("fk"), std::string::npos);
}

TEST(Cli, UnknownSubcommandIsBadInput) { EXPECT_EQ(run("bogus").exit_code, 2); }

TEST(Cli, ModelPrintsTheTables) {
  const CliRun r = run("model");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* expected : {"shoulder_horizontal", "wrist_flexion", "3.475", "0.2670", "140.0", "-90.0"}) {
    EXPECT_NE(r.out.find(expected), std::string::npos) << expected << "\n" << r.out;
  }
}

TEST(Cli, FkJsonMatchesTheLibraryToFullPrecision) {
  const CliRun r = run("fk --q-deg 10,20,-30,45,12.5,-10,25 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("T_base_tool") && j.contains("jacobian") && j.contains("gravity_torque"));

  const kinematics::RobotModel model = testing::shipped_robot();
  kinematics::Vector7 q;
  q << 10, 20, -30, 45, 12.5, -10, 25;
  q *= core::kPi / 180.0;
  kinematics::Frames f;
  kinematics::forward_kinematics(model, q, f);
  const Eigen::Matrix4d T = f.T_base_tool.matrix();
  const core::Matrix67 J = kinematics::tool_jacobian(f);
  const core::Vector7 G = kinematics::gravity_torque(model, f);
  ASSERT_EQ(j["T_base_tool"].size(), 4u);
  ASSERT_EQ(j["jacobian"].size(), 6u);
  ASSERT_EQ(j["gravity_torque"].size(), 7u);
  for (int r4 = 0; r4 < 4; ++r4) {
    for (int c = 0; c < 4; ++c) {
      EXPECT_EQ(j["T_base_tool"][r4][c].get<double>(), T(r4, c));
    }
  }
  for (int r6 = 0; r6 < 6; ++r6) {
    ASSERT_EQ(j["jacobian"][r6].size(), 7u);
    for (int c = 0; c < 7; ++c) {
      EXPECT_EQ(j["jacobian"][r6][c].get<double>(), J(r6, c));
    }
  }
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(j["gravity_torque"][i].get<double>(), G[i]);
  }
}

TEST(Cli, FkTextShowsPoseJacobianAndGravity) {
  const CliRun r = run("fk --q-deg 0,90,0,90,0,0,0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("position (m):   0.250000"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Jacobian"), std::string::npos);
  EXPECT_NE(r.out.find("Gravity torque"), std::string::npos);
}

TEST(Cli, FkRejectsBadInputWithExitCodeTwo) {
  struct Case {
    const char* args;
    const char* message;
  };
  for (const Case& c :
       {Case{"fk --q-deg 0,90,0,90,0,0", "expected 7 joint angles"},
        Case{"fk --q-deg 0,90,0,abc,0,0,0", "item 4 'abc' is not a finite number"},
        Case{"fk --q-deg 0,90,0,130,0,0,0", "joint 4 (elbow) = 130° is outside the workspace [0°, 120°]"},
        Case{"fk --q-deg 0,90,,90,0,0,0", "item 3 is empty"},
        Case{"fk --q-deg 0,90,0,nan,0,0,0", "not a finite number"}, Case{"fk", "--q-deg is required"},
        Case{"fk --q-deg 0,0,0,0,0,0,0 --robot /nonexistent.yaml", "no file named '/nonexistent.yaml'"}}) {
    const CliRun r = run(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\nstderr: " << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args;
  }
}

TEST(Cli, ABrokenRobotFileIsNamedInTheError) {
  const std::string path = ::testing::TempDir() + "/broken_robot_" + std::to_string(getpid()) + ".yaml";
  std::ofstream(path) << "name: x\njoints: 3\n";
  const CliRun r = run("model --robot " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(path), std::string::npos) << r.err;
}

TEST(Cli, ListsWhatIsShipped) {
  const CliRun exercises = run("exercises");
  ASSERT_EQ(exercises.exit_code, 0) << exercises.err;
  for (const char* name : {"elbow-flexion-slow", "elbow-flexion-fast", "elbow-forearm", "shoulder-vertical-flexion",
                           "shoulder-horizontal-flexion", "shoulder-rotation", "forearm-pronation-supination",
                           "wrist-flexion-extension", "wrist-deviation"}) {
    EXPECT_NE(exercises.out.find(name), std::string::npos) << name;
  }
  const CliRun controllers = run("controllers");
  ASSERT_EQ(controllers.exit_code, 0);
  for (const char* name : {"pid", "ctc", "smc"}) {
    EXPECT_NE(controllers.out.find(name), std::string::npos) << name;
  }
  const CliRun subjects = run("subjects");
  ASSERT_EQ(subjects.exit_code, 0);
  for (const char* name : {"s1 ", "s2 ", "s3 ", "s1-spastic"}) {
    EXPECT_NE(subjects.out.find(name), std::string::npos) << name;
  }
}

TEST(Cli, SimWritesMetricsLogAndReport) {
  const std::string dir = fresh_dir("sim_run");
  const CliRun r = run("sim --exercise wrist-deviation --controller ctc --subject s2 --seed 3 --quiet --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("wrist-deviation · ctc · s2 (seed 3)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("6 wrist_deviation"), std::string::npos) << r.out;
  const nlohmann::json m = nlohmann::json::parse(slurp(dir + "/metrics.json"));
  EXPECT_EQ(m["schema"], "exoservo.metrics/1");
  EXPECT_EQ(m["controller"], "ctc");
  EXPECT_EQ(m["exercise"], "wrist-deviation");
  EXPECT_EQ(m["subject"], "s2");
  EXPECT_EQ(m["seed"], 3);
  EXPECT_EQ(m["dt_s"], 0.0005);
  EXPECT_GT(m["ticks"].get<long>(), 20000);
  EXPECT_GT(m["joint"]["max_abs_error_deg"][5].get<double>(), 0.0);
  // The default session has the rendered camera on: frames were exposed and tracked.
  EXPECT_GT(m["vision"]["frames"].get<int>(), 400);
  EXPECT_GT(m["vision"]["detections"].get<int>(), 300);
  EXPECT_NEAR(m["vision"]["latency_ms_p50"].get<double>(), 75.0, 1.0);
  EXPECT_EQ(m["cartesian"]["measured_by"], "camera (fused with the encoders)");
  const std::string csv = slurp(dir + "/log.csv");
  EXPECT_EQ(csv.rfind("t_s,q_ref1_rad", 0), 0u);
  // 500 rows per simulated second (the default log rate).
  const double rows = static_cast<double>(std::count(csv.begin(), csv.end(), '\n') - 1);
  EXPECT_NEAR(rows / m["duration_s"].get<double>(), 500.0, 5.0);
  const std::string html = slurp(dir + "/report.html");
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_NE(html.find("wrist_deviation"), std::string::npos);
}

TEST(Cli, SimRefusesAFolderThatIsNotEmptyAndLeavesItAlone) {
  const std::string dir = fresh_dir("sim_full");
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/metrics.json") << "precious\n";
  const CliRun r = run("sim --exercise wrist-deviation --controller smc --quiet --out " + dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("not empty"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(dir + "/metrics.json"), "precious\n");
}

TEST(Cli, SimRejectsBadNamesAndFilesBeforeWritingAnything) {
  const std::string dir = fresh_dir("sim_bad");
  const std::string bad_exercise = testing::write_temp_file("bad_ex", "name: x\nspace: joint\n");
  for (const std::string& args : std::vector<std::string>{
           "--controller lqr", "--subject nobody", "--controller smc --exercise " + bad_exercise,
           "--config /nonexistent/session.yaml", "--exercise wrist-deviation --controller adaptive-tde", "--seed -3",
           "--seed 1.5"}) {
    const CliRun r = run("sim --quiet --out " + dir + " " + args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_FALSE(r.err.empty()) << args;
    EXPECT_FALSE(std::filesystem::exists(dir)) << args;
  }
  const CliRun r = run("sim --quiet --out " + dir + " --controller smc --exercise " + bad_exercise);
  EXPECT_NE(r.err.find(bad_exercise), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("missing key"), std::string::npos) << r.err;
  // A Cartesian law with a joint exercise: the message says what fits (without --controller the
  // task's own law runs: tests/session/session_test.cpp).
  const CliRun mismatch = run("sim --quiet --out " + dir + " --exercise wrist-deviation --controller adaptive-tde");
  EXPECT_NE(mismatch.err.find("use pid, ctc or smc"), std::string::npos) << mismatch.err;
  // A negative seed is refused, not wrapped around to 2⁶⁴ − 3.
  const CliRun negative = run("sim --quiet --out " + dir + " --seed -3");
  EXPECT_NE(negative.err.find("'-3' is not a whole number"), std::string::npos) << negative.err;
}

TEST(Cli, CompareRunsTheGridAndWritesTablesAndACombinedReport) {
  const std::string dir = fresh_dir("compare");
  const CliRun r = run(
      "compare --exercises wrist-deviation --controllers pid,smc --subjects s1,s3 --camera ideal --quiet --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = slurp(dir + "/comparison.md");
  EXPECT_EQ(std::count(md.begin(), md.end(), '\n'), 2 + 4);  // header, rule, four runs
  const nlohmann::json j = nlohmann::json::parse(slurp(dir + "/comparison.json"));
  ASSERT_EQ(j["runs"].size(), 4u);
  EXPECT_EQ(j["runs"][0]["controller"], "pid");
  EXPECT_EQ(j["runs"][3]["subject"], "s3");
  EXPECT_TRUE(std::filesystem::exists(dir + "/wrist-deviation--smc--s3/report.html"));
  EXPECT_NE(slurp(dir + "/report.html").find("<svg"), std::string::npos);
}

// A Cartesian grid: seed 001's Table 4 layout (one row per subject, five columns per controller:
// tracking-phase error, ‖τ‖, base-frame error, τ above 10 Hz, chattering), the JSON's Cartesian
// figures, and no joint section in a run's metrics (no joint reference to score).
TEST(Cli, CompareOfACartesianExerciseWritesTableFourAndTheBaseFrameError) {
  const std::string dir = fresh_dir("compare_cartesian");
  const CliRun r = run("compare --exercises reaching --controllers adaptive-tde,adaptive-tde-norec --subjects s1 "
                       "--camera ideal --quiet --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = slurp(dir + "/comparison.md");
  EXPECT_NE(md.find("seed 001 Table 4 layout"), std::string::npos) << md;
  const std::size_t row = md.find("\n| s1 |");
  ASSERT_NE(row, std::string::npos) << md;
  const std::string line = md.substr(row + 1, md.find('\n', row + 1) - row - 1);
  EXPECT_EQ(std::count(line.begin(), line.end(), '|'), 2 + 2 * 5) << line;
  const nlohmann::json j = nlohmann::json::parse(slurp(dir + "/comparison.json"));
  ASSERT_EQ(j["runs"].size(), 2u);
  for (const auto& run_figures : j["runs"]) {
    const double tracking = run_figures["cartesian_tracking_rms_error_m"].get<double>();
    const double base = run_figures["base_frame_tracking_rms_error_m"].get<double>();
    EXPECT_GT(tracking, 0.0);
    EXPECT_LT(tracking, 0.010);  // issue 5's goal
    EXPECT_GT(base, 0.0);
    EXPECT_LT(base, 0.010);
  }
  const nlohmann::json m = nlohmann::json::parse(slurp(dir + "/reaching--adaptive-tde--s1/metrics.json"));
  EXPECT_FALSE(m.contains("joint"));
  EXPECT_GT(m["cartesian"]["tracking"]["seconds"].get<double>(), 10.0);
  EXPECT_TRUE(m["cartesian"]["base_frame"].contains("tracking"));
}

// A rendered frame of the hand cuff 0.9 m in front of a Kinect, saved as an image file.
core::Isometry3 cuff_pose() {
  core::Isometry3 T = core::Isometry3::Identity();
  T.translation() = core::Vector3(0.05, 0.0, 0.9);
  T.linear() = (Eigen::AngleAxisd(0.3, core::Vector3::UnitX()) * Eigen::AngleAxisd(core::kPi, core::Vector3::UnitX()))
                   .toRotationMatrix();
  return T;
}

std::string render_to(const std::string& path, std::uint64_t seed) {
  const vision::CameraModel cam = vision::load_camera(testing::shipped_file("cameras", "kinect-v1"));
  vision::SimulatedCamera sim(cam, vision::load_bundle(testing::shipped_file("bundles", "hand-cuff")),
                              vision::SimulatedCameraConfig{}, seed);
  vision::save_image(path, sim.render(cuff_pose(), 0.0)->image);
  return path;
}

TEST(Cli, DetectFindsTheTagsAndTheBundleInAnImage) {
  const std::string dir = fresh_dir("detect_one");
  std::filesystem::create_directories(dir);
  const std::string image = render_to(dir + "/cuff.png", 1);
  const std::string intrinsics = testing::shipped_file("cameras", "kinect-v1");
  const CliRun r =
      run("detect " + image + " --intrinsics " + intrinsics + " --tag-size 0.035 --bundle hand-cuff --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["frame"], 0);
  ASSERT_GE(j["tags"].size(), 2u);
  for (const auto& tag : j["tags"]) {
    EXPECT_EQ(tag["corners"].size(), 4u);
    EXPECT_EQ(tag["T_cam_tag"]["quaternion"].size(), 4u);
    EXPECT_GT(tag["decision_margin"].get<double>(), 20.0);
    EXPECT_LT(tag["reprojection_error_px"].get<double>(), 1.0);
  }
  ASSERT_TRUE(j["bundle"].is_object());
  EXPECT_TRUE(j["bundle"]["valid"].get<bool>());
  const auto& t = j["bundle"]["T_cam_bundle"]["translation"];
  EXPECT_NEAR(t[0].get<double>(), 0.05, 0.01);
  EXPECT_NEAR(t[2].get<double>(), 0.9, 0.01);
  // Text output too.
  const CliRun text = run("detect " + image + " --intrinsics " + intrinsics + " --tag-size 0.035 --bundle hand-cuff");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("bundle hand-cuff: valid"), std::string::npos) << text.out;
  // Without a bundle, "bundle" is null.
  const CliRun plain = run("detect " + image + " --intrinsics " + intrinsics + " --tag-size 0.035 --json");
  EXPECT_TRUE(nlohmann::json::parse(plain.out)["bundle"].is_null());
}

TEST(Cli, DetectReadsAFolderFrameByFrame) {
  const std::string dir = fresh_dir("detect_folder");
  std::filesystem::create_directories(dir);
  for (int i = 0; i < 3; ++i) {
    render_to(dir + "/frame" + std::to_string(i) + ".png", static_cast<std::uint64_t>(10 + i));
  }
  const CliRun r = run("detect " + dir + " --intrinsics " + testing::shipped_file("cameras", "kinect-v1") +
                       " --tag-size 0.035 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 3);
  EXPECT_NE(r.out.find("\"frame\":2"), std::string::npos);
}

TEST(Cli, DetectRejectsBadInputWithoutCrashing) {
  const std::string dir = fresh_dir("detect_bad");
  std::filesystem::create_directories(dir);
  const std::string intrinsics = testing::shipped_file("cameras", "kinect-v1");
  std::ofstream(dir + "/corrupt.png") << "\x89PNG\r\n\x1a\n not a png at all";
  std::ofstream(dir + "/empty.png");
  vision::save_image(dir + "/small.png", vision::Image{320, 240, 1, std::vector<std::uint8_t>(320 * 240, 128)});
  const std::string negative = dir + "/negative.yaml";
  std::ofstream(negative)
      << "image_width: 640\nimage_height: 480\ncamera_matrix: {rows: 3, cols: 3, data: [-500, 0, 320, 0, 500, "
         "240, 0, 0, 1]}\ndistortion_coefficients: {rows: 1, cols: 5, data: [0, 0, 0, 0, 0]}\n";
  struct Case {
    std::string args;
    std::string message;
  };
  for (const Case& c :
       {Case{dir + "/corrupt.png --intrinsics " + intrinsics + " --tag-size 0.035", "corrupt.png"},
        Case{dir + "/empty.png --intrinsics " + intrinsics + " --tag-size 0.035", "empty.png"},
        Case{dir + "/small.png --intrinsics " + intrinsics + " --tag-size 0.035", "320×240"},
        Case{dir + "/nothing-here --intrinsics " + intrinsics + " --tag-size 0.035", "no such file"},
        Case{dir + "/small.png --intrinsics " + negative + " --tag-size 0.035", "focal lengths must be positive"},
        Case{dir + "/small.png --intrinsics " + intrinsics + " --tag-size -1", "--tag-size"}}) {
    const CliRun r = run("detect " + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\nstderr: " << r.err;
  }
}

// `sim --record` leaves a dataset that `dataset check`, `info` and `export` read, and the
// recording does not change the session's figures.
TEST(Cli, SimRecordsADatasetThatTheDatasetCommandsRead) {
  const std::string base = ::testing::TempDir() + "/cli_record_" + std::to_string(getpid());
  std::filesystem::remove_all(base);
  const std::string args = "sim --exercise hand-to-mouth --camera ideal --quiet --seed 4";
  const CliRun plain = run(args + " --out " + base + "/plain");
  const CliRun recorded = run(args + " --out " + base + "/out --record " + base + "/data");
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  ASSERT_EQ(recorded.exit_code, 0) << recorded.err;
  const nlohmann::json a = nlohmann::json::parse(slurp(base + "/plain/metrics.json"));
  const nlohmann::json b = nlohmann::json::parse(slurp(base + "/out/metrics.json"));
  EXPECT_EQ(a["cartesian"], b["cartesian"]);
  EXPECT_EQ(a["torque"], b["torque"]);
  EXPECT_EQ(b["recording"]["rows_dropped"], 0.0);
  EXPECT_EQ(b["recording"]["joint_rows"].get<double>(), b["ticks"].get<double>());
  const CliRun check = run("dataset check " + base + "/data");
  EXPECT_EQ(check.exit_code, 0) << check.err;
  const CliRun info = run("dataset info " + base + "/data");
  EXPECT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("complete"), std::string::npos);
  EXPECT_NE(info.out.find("2000.00"), std::string::npos);  // the joints at the loop's rate
  EXPECT_EQ(run("dataset export " + base + "/data --tum " + base + "/true.tum --truth").exit_code, 0);
  EXPECT_NE(slurp(base + "/true.tum").find("# t tx ty tz qx qy qz qw"), std::string::npos);
  // Never overwritten: the same --record again is refused before anything runs.
  const CliRun again = run(args + " --out " + base + "/out2 --record " + base + "/data");
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("--record"), std::string::npos) << again.err;
  EXPECT_FALSE(std::filesystem::exists(base + "/out2"));
  // A dataset is not the run's output folder.
  const CliRun same = run(args + " --out " + base + "/same --record " + base + "/same");
  EXPECT_EQ(same.exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(base + "/same"));
  // Not a dataset.
  const CliRun bad = run("dataset check " + base + "/out");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("no meta.yaml"), std::string::npos) << bad.err;
  std::filesystem::remove_all(base);
}

// A real `exoservo sim --record`, killed with SIGKILL while it records rows and images: every
// complete row and image reads back (`dataset check` decodes every image), and it replays.
TEST(Cli, ARecordingKilledMidSessionStillChecks) {
  const std::string base = ::testing::TempDir() + "/cli_killed_" + std::to_string(getpid());
  std::filesystem::remove_all(base);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const std::string out = base + "/out";
    const std::string data = base + "/data";
    // The rendered camera: images are being written too when it dies.
    execl(EXOSERVO_BINARY, EXOSERVO_BINARY, "sim", "--quiet", "--out", out.c_str(), "--record", data.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  // Kill it once it has recorded a few thousand ticks (however slow this build is).
  const std::string joints = base + "/data/joints/data.csv";
  const std::string estimates = base + "/data/estimates/data.csv";
  for (int i = 0; i < 2000; ++i) {
    std::error_code ec;
    const std::string images = base + "/data/cam0/data";
    if (std::filesystem::exists(estimates, ec) && std::filesystem::file_size(joints, ec) > 1000000 &&
        std::filesystem::file_size(estimates, ec) > 100000 && std::filesystem::exists(images, ec) &&
        std::distance(std::filesystem::directory_iterator(images, ec), std::filesystem::directory_iterator()) >= 5) {
      break;
    }
    usleep(10000);
  }
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the session ended before it was killed";
  const CliRun check = run("dataset check " + base + "/data");
  EXPECT_EQ(check.exit_code, 0) << check.err;
  EXPECT_NE(check.out.find("complete: false"), std::string::npos) << check.out;
  EXPECT_FALSE(std::filesystem::exists(base + "/out/metrics.json"));  // nothing half-written there
  // Summarised and exported as it is.
  const CliRun info = run("dataset info " + base + "/data");
  EXPECT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("INCOMPLETE"), std::string::npos) << info.out;
  EXPECT_EQ(run("dataset export " + base + "/data --tum " + base + "/measured.tum").exit_code, 0);
  EXPECT_EQ(run("dataset export " + base + "/data --tum " + base + "/true.tum --truth").exit_code, 0);
  EXPECT_GT(slurp(base + "/true.tum").size(), 1000u);
  // Its images import as a camera-only dataset, as cam0/data.csv lists them (a half-written
  // <ts>.tmp.png beside them is not read).
  const CliRun imported = run("dataset import " + base + "/data/cam0/data --timestamps " + base +
                              "/data/cam0/data.csv --intrinsics kinect-v1 --quiet --out " + base + "/imported");
  EXPECT_EQ(imported.exit_code, 0) << imported.err;
  EXPECT_EQ(run("dataset check " + base + "/imported").exit_code, 0);
  // And it replays, up to its last whole tick.
  const CliRun replay = run("replay " + base + "/data --quiet --out " + base + "/replay");
  EXPECT_EQ(replay.exit_code, 0) << replay.err;
  EXPECT_NE(replay.out.find("did not close cleanly"), std::string::npos) << replay.out;
  const nlohmann::json r = nlohmann::json::parse(slurp(base + "/replay/metrics.json"))["replay"];
  EXPECT_EQ(r["gamma_hat_max_difference_m"].get<double>(), 0.0);
  std::filesystem::remove_all(base);
}

// `replay` on a `sim --record` dataset with the recording's own settings reproduces its
// measurements, its γ̂ trace and its torques exactly; other tracker settings give other results,
// and the replay says by how much.
TEST(Cli, ReplayReproducesARecordingExactlyAndShowsWhatOtherTrackerSettingsChange) {
  const std::string base = ::testing::TempDir() + "/cli_replay_" + std::to_string(getpid());
  std::filesystem::remove_all(base);
  const CliRun recorded =
      run("sim --exercise hand-to-mouth --quiet --out " + base + "/sim --record " + base + "/data");
  ASSERT_EQ(recorded.exit_code, 0) << recorded.err;
  const CliRun same = run("replay " + base + "/data --quiet --out " + base + "/same");
  ASSERT_EQ(same.exit_code, 0) << same.err;
  const nlohmann::json a = nlohmann::json::parse(slurp(base + "/same/metrics.json"))["replay"];
  EXPECT_GT(a["frames_tracked"].get<int>(), 300);
  EXPECT_GT(a["measurements_compared"].get<int>(), 300);
  EXPECT_EQ(a["status_differences"], 0);
  EXPECT_EQ(a["max_position_difference_m"].get<double>(), 0.0);
  // The recorded rotation went through a quaternion in the file: equal to its rounding.
  EXPECT_LT(a["max_rotation_difference_deg"].get<double>(), 1e-9);
  EXPECT_EQ(a["gamma_hat_max_difference_m"].get<double>(), 0.0);
  EXPECT_EQ(a["torque_rms_difference_nm"].get<double>(), 0.0);
  EXPECT_TRUE(a["open_loop"].get<bool>());
  EXPECT_NE(slurp(base + "/same/report.html").find("Open loop"), std::string::npos);
  // Self-contained: with a configuration folder that holds nothing, the dataset's copies suffice.
  std::filesystem::create_directories(base + "/empty-config/robots");
  const std::string alone = "EXOSERVO_CONFIG_DIR=" + base + "/empty-config " + EXOSERVO_BINARY + " replay " + base +
                            "/data --quiet --out " + base + "/alone >" + base + "/alone.out 2>" + base + "/alone.err";
  ASSERT_EQ(std::system(alone.c_str()), 0) << slurp(base + "/alone.err");
  EXPECT_EQ(nlohmann::json::parse(slurp(base + "/alone/metrics.json"))["replay"]["gamma_hat_max_difference_m"], 0.0);
  // Another tracker: no region-of-interest tracking and a coarser full-frame search.
  std::string tracker = slurp(std::string(EXOSERVO_SOURCE_DIR) + "/config/vision/default.yaml");
  tracker.replace(tracker.find("roi_tracking: true"), 18, "roi_tracking: false");
  tracker.replace(tracker.find("decimate: 1.5"), 13, "decimate: 3.0");
  std::ofstream(base + "/coarse.yaml") << tracker;
  const CliRun other = run("replay " + base + "/data --quiet --tracker " + base + "/coarse.yaml --out " + base + "/other");
  ASSERT_EQ(other.exit_code, 0) << other.err;
  const nlohmann::json b = nlohmann::json::parse(slurp(base + "/other/metrics.json"))["replay"];
  EXPECT_GT(b["max_position_difference_m"].get<double>() + b["status_differences"].get<double>(), 0.0);
  EXPECT_GT(b["gamma_hat_max_difference_m"].get<double>(), 0.0);
  EXPECT_GT(b["torque_rms_difference_nm"].get<double>(), 0.0);
  std::filesystem::remove_all(base);
}

TEST(Cli, ReplayRefusesWhatItCannotDoBeforeWritingAnything) {
  const std::string base = ::testing::TempDir() + "/cli_replay_bad_" + std::to_string(getpid());
  std::filesystem::remove_all(base);
  ASSERT_EQ(run("sim --exercise hand-to-mouth --camera ideal --quiet --out " + base + "/sim --record " + base + "/data")
                .exit_code,
            0);
  // Estimators only, on the recorded measurements: the position task reads only their positions,
  // which the file keeps to the bit, so this replay too is exact.
  const CliRun estimators = run("replay " + base + "/data --quiet --out " + base + "/estimators");
  ASSERT_EQ(estimators.exit_code, 0) << estimators.err;
  const nlohmann::json e = nlohmann::json::parse(slurp(base + "/estimators/metrics.json"))["replay"];
  EXPECT_EQ(e["frames_tracked"], 0);
  EXPECT_GT(e["measurements_compared"].get<int>(), 300);
  EXPECT_EQ(e["gamma_hat_max_difference_m"].get<double>(), 0.0);
  EXPECT_EQ(e["torque_rms_difference_nm"].get<double>(), 0.0);
  // The ideal camera left no images, so a tracker has nothing to run on.
  const CliRun tracker = run("replay " + base + "/data --quiet --tracker " + std::string(EXOSERVO_SOURCE_DIR) +
                             "/config/vision/default.yaml --out " + base + "/a");
  EXPECT_EQ(tracker.exit_code, 2);
  EXPECT_NE(tracker.err.find("no images"), std::string::npos) << tracker.err;
  EXPECT_FALSE(std::filesystem::exists(base + "/a"));
  // Not a dataset; an --out that is not empty.
  EXPECT_EQ(run("replay " + base + "/sim --quiet --out " + base + "/b").exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(base + "/b"));
  const CliRun full = run("replay " + base + "/data --quiet --out " + base + "/sim");
  EXPECT_EQ(full.exit_code, 2);
  EXPECT_NE(full.err.find("not empty"), std::string::npos) << full.err;
  // A row spoilt in the middle of a 2 kHz stream is found while replaying (they are parsed once,
  // on the replay's reading thread): named with its line and column, and --out stays empty.
  {
    std::string joints = slurp(base + "/data/joints/data.csv");
    std::size_t at = 0;
    for (int line = 1; line <= 1000; ++line) {
      at = joints.find('\n', at) + 1;  // the start of line 1001
    }
    joints.replace(joints.find(',', at) + 1, 3, "x.y");
    std::ofstream(base + "/data/joints/data.csv", std::ios::trunc) << joints;
  }
  const CliRun spoilt = run("replay " + base + "/data --quiet --out " + base + "/d");
  EXPECT_EQ(spoilt.exit_code, 2);
  EXPECT_NE(spoilt.err.find("joints/data.csv line 1001, column 2 (q1_rad)"), std::string::npos) << spoilt.err;
  EXPECT_FALSE(std::filesystem::exists(base + "/d"));
  // A dataset whose estimates were cut: named.
  std::filesystem::remove(base + "/data/estimates/data.csv");
  const CliRun cut = run("replay " + base + "/data --quiet --out " + base + "/c");
  EXPECT_EQ(cut.exit_code, 2);
  EXPECT_NE(cut.err.find("estimates"), std::string::npos) << cut.err;
  EXPECT_FALSE(std::filesystem::exists(base + "/c"));
  const CliRun checked = run("dataset check " + base + "/data");
  EXPECT_EQ(checked.exit_code, 2);
  EXPECT_NE(checked.err.find("estimates/data.csv: missing (a dataset produced by `sim` has it)"), std::string::npos)
      << checked.err;
  std::filesystem::remove_all(base);
}

}  // namespace
}  // namespace exoservo

namespace exoservo {
namespace {

// A copy of the shipped subject s1 with an `envelope:` section.
std::string subject_with_envelope(const std::string& dir, const std::string& envelope) {
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/s1-envelope.yaml";
  std::ofstream(path) << testing::slurp(std::string(EXOSERVO_SOURCE_CONFIG_DIR) + "/subjects/s1.yaml") << "\n"
                      << envelope;
  return path;
}

TEST(Cli, AnExerciseBeyondThePatientsEnvelopeIsRefusedBeforeItRuns) {
  const std::string dir = testing::fresh_dir("envelope_narrow");
  // elbow-flexion-slow goes from 90° to 20° and 110°: this patient may only reach 40°..120°.
  const std::string subject = subject_with_envelope(
      dir, "envelope:\n  lower_deg: [0, 0, -80, 40, -80, -30, -50]\n  upper_deg: [140, 140, 75, 120, 85, 20, 60]\n");
  const testing::CliRun r = testing::run("sim --quiet --exercise elbow-flexion-slow --controller ctc --subject " +
                                         subject + " --out " + dir + "/out");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("joint 4 (elbow) reaches"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("outside the patient's envelope [40.0°, 120.0°]"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out"));
}

TEST(Cli, AnEnvelopeBeyondTheRobotIsAConfigError) {
  const std::string dir = testing::fresh_dir("envelope_wide");
  const std::string subject = subject_with_envelope(
      dir, "envelope:\n  lower_deg: [0, 0, -80, 0, -80, -30, -50]\n  upper_deg: [140, 140, 75, 170, 85, 20, 60]\n");
  const testing::CliRun r = testing::run("sim --quiet --exercise elbow-flexion-slow --controller ctc --subject " +
                                         subject + " --out " + dir + "/out");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("s1-envelope.yaml"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("envelope.upper_deg"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("beyond the robot's workspace"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out"));
}

TEST(Cli, AnExerciseInsideTheEnvelopeRuns) {
  const std::string dir = testing::fresh_dir("envelope_ok");
  const std::string subject = subject_with_envelope(
      dir, "envelope:\n  lower_deg: [0, 0, -30, 10, -30, -30, -30]\n  upper_deg: [60, 60, 30, 120, 30, 20, 30]\n"
           "  max_velocity_deg_s: [60, 60, 60, 60, 60, 60, 60]\n  max_hand_speed_m_s: 0.5\n");
  const testing::CliRun r = testing::run("sim --quiet --camera off --exercise elbow-flexion-slow --controller ctc --subject " +
                                         subject + " --out " + dir + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json m = nlohmann::json::parse(testing::slurp(dir + "/out/metrics.json"));
  EXPECT_FALSE(m["safety"]["stopped"].get<bool>());
}

TEST(Cli, AnExerciseFasterThanTheEnvelopesHandSpeedIsRefused) {
  const std::string dir = testing::fresh_dir("envelope_hand");
  const std::string subject = subject_with_envelope(
      dir, "envelope:\n  lower_deg: [0, 0, -30, 10, -30, -30, -30]\n  upper_deg: [60, 60, 30, 120, 30, 20, 30]\n"
           "  max_hand_speed_m_s: 0.05\n");
  // reaching's path moves the hand at up to 0.08 m/s (its max_speed_m_s).
  const testing::CliRun r = testing::run("sim --quiet --camera ideal --exercise reaching --controller adaptive-tde --subject " +
                                         subject + " --out " + dir + "/out");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("exercise reaching: the hand moves at 0.05"), std::string::npos) << r.err;  // the first sample beyond
  EXPECT_NE(r.err.find("faster than the patient's envelope allows (0.050 m/s"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out"));
}

}  // namespace
}  // namespace exoservo
