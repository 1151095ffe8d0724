#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "exoservo/core/error.hpp"
#include "exoservo/report/html_report.hpp"
#include "exoservo/report/metrics.hpp"
#include "exoservo/report/output_files.hpp"
#include "exoservo/report/svg_plot.hpp"

namespace exoservo::report {
namespace {

// A log as the report reads it: the loop's records and the truth beside them.
struct Tick {
  control::TickRecord rec;
  core::TruthSample truth;
};
struct Log {
  std::vector<control::TickRecord> records;
  std::vector<core::TruthSample> truth;
  void push(const Tick& s) {
    records.push_back(s.rec);
    truth.push_back(s.truth);
  }
  operator SessionView() const { return SessionView(records, truth); }  // NOLINT: a test convenience
};

Log synthetic_log(int n) {
  Log log;
  for (int k = 0; k < n; ++k) {
    Tick s;
    s.rec.t = s.truth.t = k * 0.001;
    s.rec.phase = control::SessionPhase::kExercising;
    s.rec.q_ref[3] = 0.01 * (k % 2 == 0 ? 1 : -1);                      // ±0.01 rad error on joint 4
    s.rec.x_ref = s.truth.x_ref = core::Vector3(0.003, 0.004, 0.0);  // 5 mm from the origin
    s.rec.tau_sent[0] = k % 2 == 0 ? 1.0 : 3.0;                        // alternating: 2 N·m every tick
    log.push(s);
  }
  return log;
}

RunInfo info() {
  RunInfo i;
  i.controller = "ctc";
  i.exercise = "test";
  i.subject = "s1";
  i.dt = 0.001;
  i.joint_names = {"a", "b", "c", "d", "e", "f", "g"};
  i.moving_joints = {3};
  i.tick_us = {1, 2, 3, 4, 100};
  return i;
}

TEST(Metrics, FollowTheDefinitionsOfBrahmiSection43) {
  const Metrics m = compute_metrics(synthetic_log(1000), info());
  EXPECT_EQ(m.ticks, 1000);
  EXPECT_NEAR(m.rms_error_deg[3], core::rad_to_deg(0.01), 1e-12);
  EXPECT_NEAR(m.max_abs_error_deg[3], core::rad_to_deg(0.01), 1e-12);
  EXPECT_EQ(m.rms_error_deg[0], 0.0);
  EXPECT_NEAR(m.cartesian_rms_m, 0.005, 1e-15);
  EXPECT_NEAR(m.torque_rms_norm_nm, std::sqrt((1.0 + 9.0) / 2.0), 1e-12);
  EXPECT_NEAR(m.chattering_nm, 2.0, 1e-12);
  EXPECT_EQ(m.worst_moving_joint, 3);
  EXPECT_EQ(m.tick_us_p50, 3.0);
  EXPECT_EQ(m.tick_us_max, 100.0);
}

// The measured error is the reference against the encoders, the true one against the true joint:
// an encoder whose reading equals the reference while the true joint sits 0.005 rad below it (its
// zero offset) shows the offset in the true error only.
TEST(Metrics, TheMeasuredJointErrorIsAgainstTheEncodersAndMissesTheirZeroOffset) {
  Log log;
  for (int k = 0; k < 100; ++k) {
    Tick s;
    s.rec.t = s.truth.t = k * 0.001;
    s.rec.phase = control::SessionPhase::kExercising;
    s.rec.q_ref[3] = 0.5;
    s.rec.q[3] = 0.5;             // the encoder reads the reference ...
    s.truth.q[3] = 0.5 - 0.005;   // ... 0.005 rad above the true joint (its zero offset)
    s.rec.q[4] = 0.2;             // joint 5: the law's error as measured, 0.2 rad
    s.truth.q[4] = 0.2;
    log.push(s);
  }
  const Metrics m = compute_metrics(log, info());
  EXPECT_NEAR(m.max_abs_error_deg[3], core::rad_to_deg(0.005), 1e-12);
  EXPECT_EQ(m.measured_max_abs_error_deg[3], 0.0);
  EXPECT_NEAR(m.measured_max_abs_error_deg[4], core::rad_to_deg(0.2), 1e-12);
  EXPECT_EQ(m.worst_moving_measured_joint, 3);  // the one moving joint of info()
  EXPECT_EQ(m.worst_moving_measured_max_abs_error_deg, 0.0);
}

TEST(Metrics, JsonHasTheDesignSchema) {
  const RunInfo i = info();
  const nlohmann::json j = nlohmann::json::parse(metrics_json(compute_metrics(synthetic_log(10), i), i));
  EXPECT_EQ(j["schema"], "exoservo.metrics/1");
  for (const char* key : {"controller", "exercise", "subject", "seed", "duration_s", "ticks", "dt_s", "joint",
                          "cartesian", "torque", "vision", "timing", "safety"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["joint"]["rms_error_deg"].size(), 7u);
  EXPECT_EQ(j["joint"]["tracking_rms_error_deg"].size(), 7u);
  EXPECT_EQ(j["joint"]["max_abs_error_deg"].size(), 7u);
  EXPECT_TRUE(j["cartesian"].contains("rms_error_measured_m"));
  EXPECT_TRUE(j["torque"].contains("chattering"));
  EXPECT_TRUE(j["timing"].contains("tick_us_p99"));
  EXPECT_EQ(j["safety"]["stopped"], false);
}

// A Cartesian session's log of n ticks, `fill` setting each one.
template <typename Fill>
Log cartesian_log(std::size_t n, Fill&& fill) {
  Log log;
  for (std::size_t k = 0; k < n; ++k) {
    Tick s;
    s.rec.phase = control::SessionPhase::kExercising;
    fill(k, s);
    log.push(s);
  }
  return log;
}

RunInfo cartesian_info(const std::string& task) {
  RunInfo i = info();
  i.cartesian = true;
  i.task = task;
  return i;
}

TEST(Metrics, PoseTasksReportTheOrientationErrorAndPositionTasksDoNot) {
  const Log log =
      cartesian_log(4, [](std::size_t k, Tick& s) { s.truth.orientation_error_rad = k % 2 == 0 ? 0.0 : 0.02; });
  RunInfo i = cartesian_info("pose");
  const Metrics m = compute_metrics(log, i);
  EXPECT_NEAR(m.orientation_rms_deg, core::rad_to_deg(0.02) / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(m.orientation_max_deg, core::rad_to_deg(0.02), 1e-12);
  EXPECT_NEAR(nlohmann::json::parse(metrics_json(m, i))["cartesian"]["max_orientation_error_deg"].get<double>(),
              core::rad_to_deg(0.02), 1e-12);
  i.task = "position";  // the orientation is free: no figure for it
  EXPECT_FALSE(nlohmann::json::parse(metrics_json(m, i))["cartesian"].contains("max_orientation_error_deg"));
}

// 10 ticks settling 1 mm off, 20 with the path running 3 mm off, 10 in the dwell after it 2 mm off.
TEST(Metrics, TheTrackingPhaseIsScoredApartFromTheSettleBeforeAndTheDwellAfter) {
  const Log log = cartesian_log(40, [](std::size_t k, Tick& s) {
    s.rec.t = s.truth.t = 0.001 * static_cast<double>(k);
    const bool settling = k < 10;
    s.rec.phase = settling ? control::SessionPhase::kSettling : control::SessionPhase::kExercising;
    s.rec.tracking = k >= 10 && k < 30;
    const double e = settling ? 0.001 : s.rec.tracking ? 0.003 : 0.002;
    s.truth.x = core::Vector3(0.0, e, 0.0);
    s.truth.x_base = core::Vector3(0.0, 0.0, 2.0 * e);  // another frame, another error
  });
  RunInfo i = cartesian_info("position");
  i.dt = 0.001;
  const Metrics m = compute_metrics(log, i);
  EXPECT_NEAR(m.cartesian_rms_m, std::sqrt((10 * 1e-6 + 20 * 9e-6 + 10 * 4e-6) / 40), 1e-15);
  EXPECT_NEAR(m.tracking.rms_m, 0.003, 1e-15);
  EXPECT_NEAR(m.tracking.seconds, 0.020, 1e-12);
  EXPECT_NEAR(m.before_path.rms_m, 0.001, 1e-15);
  EXPECT_NEAR(m.before_path.seconds, 0.010, 1e-12);
  EXPECT_NEAR(m.after_path.max_m, 0.002, 1e-15);
  EXPECT_NEAR(m.base_frame_tracking.rms_m, 0.006, 1e-15);
  EXPECT_NEAR(m.base_frame.max_m, 0.006, 1e-15);
  const nlohmann::json j = nlohmann::json::parse(metrics_json(m, i));
  EXPECT_NEAR(j["cartesian"]["tracking"]["rms_error_m"].get<double>(), 0.003, 1e-15);
  EXPECT_NEAR(j["cartesian"]["base_frame"]["tracking"]["rms_error_m"].get<double>(), 0.006, 1e-15);
  // A Cartesian task has no joint reference: no joint "errors" against the posture it holds.
  EXPECT_FALSE(j.contains("joint"));
}

TEST(Metrics, TheElbowSwivelIsReportedFromTheFirstMeasurementOn) {
  const double swivel[] = {0.5, 0.1, -0.05, 0.2, 0.12};  // rad
  const Log log = cartesian_log(5, [&swivel](std::size_t k, Tick& s) {
    // The first tick waits for the camera.
    s.rec.phase = k == 0 ? control::SessionPhase::kAcquiring : control::SessionPhase::kExercising;
    s.truth.swivel_rad = swivel[k];
  });
  const RunInfo i = cartesian_info("position");
  const Metrics m = compute_metrics(log, i);
  // Before the first measurement there is no task: its 0.5 rad is not counted.
  EXPECT_NEAR(m.swivel_start_deg, core::rad_to_deg(0.1), 1e-12);
  EXPECT_NEAR(m.swivel_end_deg, core::rad_to_deg(0.12), 1e-12);
  EXPECT_NEAR(m.swivel_min_deg, core::rad_to_deg(-0.05), 1e-12);
  EXPECT_NEAR(m.swivel_max_deg, core::rad_to_deg(0.2), 1e-12);
  const nlohmann::json j = nlohmann::json::parse(metrics_json(m, i))["cartesian"]["elbow_swivel_deg"];
  EXPECT_NEAR(j["max"].get<double>(), core::rad_to_deg(0.2), 1e-12);
  EXPECT_NEAR(j["start"].get<double>(), core::rad_to_deg(0.1), 1e-12);
}

TEST(LogCsv, HasOneHeaderAndOneRowPerStride) {
  const std::string csv = log_csv(synthetic_log(100), 4);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 25);
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(header.rfind("t_s,q_ref1_rad", 0), 0u);
  EXPECT_NE(header.find("tau_joint7_nm"), std::string::npos);
  // 9 joint vectors, 3 positions, safety; phase, fusion, γ̂ (5), Ĥ and ε̂ (7 each), prediction
  // error, orientation error, swivel angle; the resistance estimate (7) and the task's rate.
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), 9 * 7 + 9 + 1 + 2 + 5 + 2 * 7 + 3 + 7 + 1);
  EXPECT_EQ(header.substr(header.rfind(',') + 1), "task_rate");
  EXPECT_NE(header.find("swivel_deg,resistance1_nm"), std::string::npos);
  EXPECT_NE(header.find("eps_hat7_rad_s2"), std::string::npos);
}

TEST(Svg, TicksAreRoundAndCoverTheRange) {
  EXPECT_EQ(nice_ticks(0, 10, 5), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  EXPECT_EQ(nice_ticks(-0.3, 0.3, 3), (std::vector<double>{-0.2, 0, 0.2}));
  const std::string svg = line_plot({{"a<b", {0, 1, 2}, {0, 1, 0}, "red", false}}, {"T", "x", "y"});
  EXPECT_NE(svg.find("<polyline"), std::string::npos);
  EXPECT_NE(svg.find("a&lt;b"), std::string::npos);
}

TEST(Svg, DecimationKeepsThePeak) {
  std::vector<double> x, y;
  for (int k = 0; k < 100000; ++k) {
    x.push_back(k);
    y.push_back(k == 54321 ? 7.0 : 0.0);
  }
  const std::string svg = line_plot({{"s", x, y, "red", false}}, {"T", "x", "y", 760, 240, 500});
  // The spike survives: the y axis is scaled to reach it (a tick labelled 6).
  EXPECT_NE(svg.find(">6<"), std::string::npos);
}

TEST(Html, ReportIsSelfContained) {
  const RunInfo i = info();
  const Log log = synthetic_log(50);
  const std::string html = html_report(log, i, compute_metrics(log, i));
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_EQ(html.find("http://"), html.find("http://www.w3.org/2000/svg"));  // only the SVG namespace
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
}

TEST(Html, AFigureThatRoundsToZeroHasNoSign) {
  // The swivel starts at −1e−5°, a rounding residue: the summary says 0.0, not −0.0.
  const Log log = cartesian_log(3, [](std::size_t k, Tick& s) {
    s.rec.t = s.truth.t = 0.001 * static_cast<double>(k);
    s.truth.swivel_rad = k == 0 ? -2e-7 : -0.02;
  });
  const RunInfo i = cartesian_info("position");
  const std::string html = html_report(log, i, compute_metrics(log, i));
  EXPECT_NE(html.find("<td>0.0 → -1.1, -1.1 … 0.0</td>"), std::string::npos);
  EXPECT_EQ(html.find("-0.0"), std::string::npos);
}

TEST(SessionView, RecordsAndTruthOfDifferentLengthsAreRefused) {
  Log log = synthetic_log(3);
  log.truth.pop_back();
  EXPECT_THROW(SessionView(log.records, log.truth), InputError);
}

TEST(OutputFiles, AnExistingNonEmptyFolderIsRefusedAndLeftAlone) {
  const std::string dir = ::testing::TempDir() + "/out_" + std::to_string(getpid());
  std::filesystem::remove_all(dir);
  prepare_output_dir(dir);  // new: created
  prepare_output_dir(dir);  // empty: fine
  write_file_atomically(dir + "/metrics.json", "{}\n");
  EXPECT_THROW(prepare_output_dir(dir), InputError);
  std::ifstream in(dir + "/metrics.json");
  std::string content((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(content, "{}\n");
  // No temporary file is left beside it.
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) {
    ++files;
  }
  EXPECT_EQ(files, 1);
  EXPECT_THROW(write_file_atomically("/nonexistent/dir/x.json", "x"), InputError);
}

TEST(OutputFiles, FilesWrittenTogetherAreAllThereOrNoneIs) {
  const std::string dir = ::testing::TempDir() + "/together_" + std::to_string(getpid());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  write_files_together({{dir + "/a.yaml", "a\n"}, {dir + "/b.json", "{}\n"}});
  EXPECT_TRUE(std::filesystem::exists(dir + "/a.yaml"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/b.json"));
  // The second cannot be written: the first is not left behind, nor any temporary.
  EXPECT_THROW(write_files_together({{dir + "/c.yaml", "c\n"}, {dir + "/missing/d.json", "{}\n"}}), InputError);
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) {
    ++files;
  }
  EXPECT_EQ(files, 2);
  // Every file written, but the second cannot be moved into place (a folder stands there): the
  // first, moved already, is taken back out.
  std::filesystem::create_directories(dir + "/e.json/inside");
  EXPECT_THROW(write_files_together({{dir + "/d.yaml", "d\n"}, {dir + "/e.json", "{}\n"}}), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir + "/d.yaml"));
  files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) {
    ++files;
  }
  EXPECT_EQ(files, 3);  // a.yaml, b.json and the folder: no temporary either
}

}  // namespace
}  // namespace exoservo::report
