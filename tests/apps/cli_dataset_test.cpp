// The datasets' commands on the shipped sample (datasets/samples/README.md) and on imported
// videos and image folders: check, info, export, import, and replay, camera-only included.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.hpp"

namespace exoservo {
namespace {

namespace fs = std::filesystem;
using testing::CliRun;
using testing::fresh_dir;
using testing::run;
using testing::slurp;

const std::string kSample = std::string(EXOSERVO_SOURCE_DIR) + "/datasets/samples/reach-short";
const std::string kIntrinsics = std::string(EXOSERVO_SOURCE_DIR) + "/config/cameras/kinect-v1.yaml";

std::uint64_t folder_bytes(const std::string& dir) {
  std::uint64_t n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) {
      n += e.file_size();
    }
  }
  return n;
}

std::size_t lines(const std::string& text) { return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')); }

// The recorded valid measurements' positions by capture time (ns), from measurements/data.csv.
std::map<std::int64_t, std::array<double, 3>> recorded_positions(const std::string& dataset) {
  std::map<std::int64_t, std::array<double, 3>> out;
  std::istringstream in(slurp(dataset + "/measurements/data.csv"));
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream fields(line);
    for (std::string x; std::getline(fields, x, ',');) {
      f.push_back(x);
    }
    if (f.size() > 6 && f[3] == "valid") {
      out[std::stoll(f[1])] = {std::stod(f[4]), std::stod(f[5]), std::stod(f[6])};
    }
  }
  return out;
}

TEST(Cli, TheShippedSampleChecksReplaysExactlyAndExports) {
  // The budget for a sample kept in the repository.
  EXPECT_LT(folder_bytes(kSample), 5'000'000u);
  const CliRun check = run("dataset check " + kSample);
  ASSERT_EQ(check.exit_code, 0) << check.err;
  EXPECT_NE(check.out.find("a valid exoservo.dataset/2 dataset"), std::string::npos) << check.out;
  const CliRun info = run("dataset info " + kSample);
  ASSERT_EQ(info.exit_code, 0) << info.err;
  for (const char* stream : {"joints", "measurements", "events", "truth", "estimates", "cam0"}) {
    EXPECT_NE(info.out.find(stream), std::string::npos) << stream << "\n" << info.out;
  }
  const std::string base = fresh_dir("cli_sample");
  fs::create_directories(base);
  ASSERT_EQ(run("dataset export " + kSample + " --tum " + base + "/measured.tum").exit_code, 0);
  ASSERT_EQ(run("dataset export " + kSample + " --tum " + base + "/true.tum --truth").exit_code, 0);
  // One line per valid measurement, one per tick, plus the two header lines.
  EXPECT_EQ(lines(slurp(base + "/measured.tum")), recorded_positions(kSample).size() + 2);
  EXPECT_EQ(lines(slurp(base + "/true.tum")), lines(slurp(kSample + "/truth/data.csv")) - 1 + 2);

  // Replayed with its own files it reproduces itself to the bit. The sample was recorded by an
  // earlier build, so this also detects any change to the loop's arithmetic (that replay is exact
  // as such is tested on a fresh recording: Cli.ReplayReproducesARecordingExactly...). After a
  // change made on purpose, record the sample again (datasets/samples/README.md).
  const CliRun replay = run("replay " + kSample + " --quiet --out " + base + "/replay");
  ASSERT_EQ(replay.exit_code, 0) << replay.err;
  const nlohmann::json r = nlohmann::json::parse(slurp(base + "/replay/metrics.json"))["replay"];
  EXPECT_EQ(r["mode"], "tracker on the recorded images");
  EXPECT_GT(r["measurements_compared"].get<int>(), 40);
  EXPECT_EQ(r["status_differences"], 0);
  EXPECT_EQ(r["max_position_difference_m"].get<double>(), 0.0);
  EXPECT_EQ(r["gamma_hat_max_difference_m"].get<double>(), 0.0);
  EXPECT_EQ(r["torque_rms_difference_nm"].get<double>(), 0.0);
  // Scored against the simulator's truth: the replayed measurements are the recorded ones, so
  // their errors are too, and the RMS is the one computed here from the files themselves
  // (measurements/ against truth/ at the first tick at or after each stamp). The camera's scale error
  // (uncertainty.camera_scale: the true focal length 0.5 % longer than the intrinsics say) alone
  // would shorten every depth by 0.5 % of ~0.74 m, 3.7 mm: the error is of that order, not zero.
  const nlohmann::json truth = r["against_truth"];
  EXPECT_EQ(truth["measurements_replayed"], r["measurements_compared"]);
  EXPECT_EQ(truth["position_error_rms_m"], truth["recorded_position_error_rms_m"]);
  {
    std::map<std::int64_t, std::array<double, 3>> true_positions;
    std::istringstream in(slurp(kSample + "/truth/data.csv"));
    std::string row;
    std::getline(in, row);
    while (std::getline(in, row)) {
      std::vector<double> f;
      std::stringstream fields(row);
      for (std::string x; std::getline(fields, x, ',');) {
        f.push_back(std::stod(x));
      }
      true_positions[static_cast<std::int64_t>(f[0])] = {f[8], f[9], f[10]};
    }
    double sq = 0.0;
    std::size_t n = 0;
    for (const auto& [t, p] : recorded_positions(kSample)) {
      // The truth at the first tick at or after the stamp (the capture, to the stamp's noise).
      const auto at = true_positions.lower_bound(t);
      ASSERT_NE(at, true_positions.end());
      const std::array<double, 3>& q = at->second;
      sq += (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]);
      ++n;
    }
    const double rms = std::sqrt(sq / static_cast<double>(n));
    EXPECT_NEAR(truth["position_error_rms_m"].get<double>(), rms, 1e-12);
    EXPECT_GT(rms, 0.2e-3);
    EXPECT_LT(rms, 2.0 * 0.005 * 0.74);
  }
  EXPECT_EQ(truth["gamma_hat_final_error_m"], truth["recorded_gamma_hat_final_error_m"]);
  // The tracker's settings by name (config/vision/default.yaml, which the sample was recorded
  // with) are its copy's: the same replay.
  const CliRun named = run("replay " + kSample + " --tracker default --quiet --out " + base + "/named");
  ASSERT_EQ(named.exit_code, 0) << named.err;
  EXPECT_EQ(nlohmann::json::parse(slurp(base + "/named/metrics.json"))["replay"]["gamma_hat_max_difference_m"], 0.0);
  // The estimators alone, on the recorded measurements: no tracker, and the same γ̂ and torques.
  const CliRun estimators = run("replay " + kSample + " --recorded-measurements --quiet --out " + base + "/estimators");
  ASSERT_EQ(estimators.exit_code, 0) << estimators.err;
  const nlohmann::json e = nlohmann::json::parse(slurp(base + "/estimators/metrics.json"))["replay"];
  EXPECT_EQ(e["frames_tracked"], 0);
  EXPECT_EQ(e["gamma_hat_max_difference_m"].get<double>(), 0.0);
  EXPECT_EQ(e["torque_rms_difference_nm"].get<double>(), 0.0);
  // log.csv: one row every stride-th tick (ticks of 0.5 ms) from the first, none missing.
  {
    std::istringstream log(slurp(base + "/estimators/log.csv"));
    std::string row;
    std::getline(log, row);
    std::vector<double> t;
    while (std::getline(log, row)) {
      t.push_back(std::stod(row.substr(0, row.find(','))));
    }
    ASSERT_GT(t.size(), 2u);
    std::istringstream joints(slurp(kSample + "/joints/data.csv"));
    std::string first_tick;
    std::getline(joints, first_tick);
    std::getline(joints, first_tick);
    const double first_tick_s = 1e-9 * std::stod(first_tick.substr(0, first_tick.find(',')));
    EXPECT_NEAR(t[0], first_tick_s, 1e-6);
    const auto stride = std::llround((t[1] - t[0]) / 0.0005);
    ASSERT_GE(stride, 1);
    for (std::size_t k = 1; k < t.size(); ++k) {
      EXPECT_NEAR(t[k] - t[k - 1], stride * 0.0005, 1e-6) << k;
    }
    const auto ticks = e["ticks"].get<long long>();
    EXPECT_EQ(static_cast<long long>(t.size()), (ticks + stride - 1) / stride);
  }

  // The same recording as the format's first version wrote it (joints/data.csv without `fresh`,
  // every tick read as fresh, as every tick of a `sim` recording is): still checked, and replayed
  // to the bit.
  const std::string v1 = base + "/v1";
  fs::copy(kSample, v1, fs::copy_options::recursive);
  {
    std::istringstream in(slurp(v1 + "/joints/data.csv"));
    std::string joints;
    for (std::string line; std::getline(in, line);) {
      joints += line.substr(0, line.rfind(',')) + "\n";
    }
    std::ofstream(v1 + "/joints/data.csv", std::ios::trunc) << joints;
    std::string meta = slurp(v1 + "/meta.yaml");
    meta.replace(meta.find("exoservo.dataset/2"), 18, "exoservo.dataset/1");
    std::ofstream(v1 + "/meta.yaml", std::ios::trunc) << meta;
  }
  const CliRun v1_check = run("dataset check " + v1);
  ASSERT_EQ(v1_check.exit_code, 0) << v1_check.out << v1_check.err;
  EXPECT_NE(v1_check.out.find("a valid exoservo.dataset/1 dataset"), std::string::npos) << v1_check.out;
  const CliRun v1_replay = run("replay " + v1 + " --recorded-measurements --quiet --out " + base + "/v1-replay");
  ASSERT_EQ(v1_replay.exit_code, 0) << v1_replay.err;
  const nlohmann::json v = nlohmann::json::parse(slurp(base + "/v1-replay/metrics.json"))["replay"];
  EXPECT_EQ(v["ticks"], e["ticks"]);
  EXPECT_EQ(v["gamma_hat_max_difference_m"].get<double>(), 0.0);
  EXPECT_EQ(v["torque_rms_difference_nm"].get<double>(), 0.0);
  fs::remove_all(base);
}

// A camera-only dataset from the sample's own images: the tracker alone, run again without the
// loop's predictions, finds the poses the loop measured.
TEST(Cli, ImportMakesACameraOnlyDatasetThatReplaysVisionOnly) {
  const std::string base = fresh_dir("cli_import");
  // A folder of images with the capture times of a EuRoC-style CSV (the sample's cam0/data.csv).
  const CliRun imported = run("dataset import " + kSample + "/cam0/data --timestamps " + kSample +
                              "/cam0/data.csv --intrinsics " + kIntrinsics + " --quiet --out " + base + "/folder");
  ASSERT_EQ(imported.exit_code, 0) << imported.err;
  const CliRun check = run("dataset check " + base + "/folder");
  EXPECT_EQ(check.exit_code, 0) << check.err << check.out;
  const CliRun info = run("dataset info " + base + "/folder");
  EXPECT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("import by exoservo"), std::string::npos) << info.out;
  // Same images, same times: the imported capture times and names are the recorded ones (the
  // sequence numbers count the imported frames: the recording's skip where its camera dropped one).
  const auto without_sequence = [](const std::string& csv) {
    std::string out;
    std::istringstream in(csv);
    for (std::string line; std::getline(in, line);) {
      out += line.substr(0, line.rfind(',')) + "\n";
    }
    return out;
  };
  EXPECT_EQ(without_sequence(slurp(base + "/folder/cam0/data.csv")), without_sequence(slurp(kSample + "/cam0/data.csv")));
  // Camera-only datasets have no measurements to export.
  const CliRun exported = run("dataset export " + base + "/folder --tum " + base + "/x.tum");
  EXPECT_EQ(exported.exit_code, 2);
  EXPECT_NE(exported.err.find("camera-only"), std::string::npos) << exported.err;

  const CliRun replay = run("replay " + base + "/folder --quiet --out " + base + "/replay");
  ASSERT_EQ(replay.exit_code, 0) << replay.err;
  const nlohmann::json r = nlohmann::json::parse(slurp(base + "/replay/metrics.json"))["replay"];
  EXPECT_TRUE(r["camera_only"].get<bool>());
  const std::size_t images = lines(slurp(kSample + "/cam0/data.csv")) - 1;
  EXPECT_EQ(r["frames_tracked"].get<std::size_t>(), images);
  // The sample's camera is noise-free on a plain background (to keep it small): detection is easy
  // here; what this checks is that the camera-only replay tracks at all without the loop's priors.
  EXPECT_GT(r["detection_rate"].get<double>(), 0.9);
  EXPECT_NE(slurp(base + "/replay/report.html").find("Camera only"), std::string::npos);
  // Against the loop's measurements of the same images. Where the region searched and the
  // prediction are the same the corners, and so the poses, are the same; where they are not
  // (the loop predicted from the encoders, this replay from the last pose) the detector works at
  // another decimation: corner noise of ~0.2 px moves a single 6 cm tag's depth at 0.74 m by
  // z²σ/(f·L) ≈ 3.5 mm. Most poses therefore agree closely, every one within a few such σ.
  const std::map<std::int64_t, std::array<double, 3>> recorded = recorded_positions(kSample);
  std::istringstream log(slurp(base + "/replay/log.csv"));
  std::string line;
  std::getline(log, line);
  std::vector<double> differences;
  while (std::getline(log, line)) {
    std::vector<std::string> f;
    std::stringstream fields(line);
    for (std::string x; std::getline(fields, x, ',');) {
      f.push_back(x);
    }
    ASSERT_EQ(f.size(), 13u) << line;
    const auto t = static_cast<std::int64_t>(std::llround(std::stod(f[0]) * 1e9));
    const auto it = recorded.find(t);
    if (f[2] == "valid" && it != recorded.end()) {
      double d = 0.0;
      for (int i = 0; i < 3; ++i) {
        d = std::max(d, std::abs(std::stod(f[3 + static_cast<std::size_t>(i)]) - it->second[static_cast<std::size_t>(i)]));
      }
      differences.push_back(d);
    }
  }
  ASSERT_GT(differences.size(), recorded.size() * 9 / 10);
  std::sort(differences.begin(), differences.end());
  EXPECT_LT(differences[differences.size() / 2], 0.5e-3);
  EXPECT_LT(differences.back(), 10e-3);

  // A video (MJPEG, lossy) at a frame rate: the same session, tracked through compression.
  const std::string video = base + "/session.avi";
  {
    cv::VideoWriter writer(video, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 30.0, cv::Size(640, 480), true);
    ASSERT_TRUE(writer.isOpened());
    std::istringstream rows(slurp(kSample + "/cam0/data.csv"));
    std::getline(rows, line);
    while (std::getline(rows, line)) {
      const std::string file = line.substr(line.find(',') + 1, line.rfind(',') - line.find(',') - 1);
      const cv::Mat gray = cv::imread(kSample + "/cam0/data/" + file, cv::IMREAD_GRAYSCALE);
      ASSERT_FALSE(gray.empty()) << file;
      cv::Mat bgr;
      cv::merge(std::vector<cv::Mat>{gray, gray, gray}, bgr);
      writer.write(bgr);
    }
  }
  const CliRun from_video =
      run("dataset import " + video + " --fps 30 --intrinsics " + kIntrinsics + " --quiet --out " + base + "/video");
  ASSERT_EQ(from_video.exit_code, 0) << from_video.err;
  EXPECT_EQ(lines(slurp(base + "/video/cam0/data.csv")) - 1, images);
  EXPECT_NE(slurp(base + "/video/cam0/data.csv").find("\n33333333,33333333.png,1\n"), std::string::npos);
  const CliRun video_replay = run("replay " + base + "/video --quiet --out " + base + "/video-replay");
  ASSERT_EQ(video_replay.exit_code, 0) << video_replay.err;
  const nlohmann::json v = nlohmann::json::parse(slurp(base + "/video-replay/metrics.json"))["replay"];
  EXPECT_GT(v["detection_rate"].get<double>(), 0.9);
  fs::remove_all(base);
}

TEST(Cli, ImportRefusesBadInputAndLeavesNothing) {
  const std::string base = fresh_dir("cli_import_bad");
  fs::create_directories(base + "/images");
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(kSample + "/cam0/data")) {
    names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  for (std::size_t i = 0; i < 4; ++i) {
    fs::copy_file(kSample + "/cam0/data/" + names[i], base + "/images/frame" + std::to_string(i) + ".png");
  }
  const std::string import = "dataset import " + base + "/images --intrinsics " + kIntrinsics + " --quiet --out " +
                             base + "/out";
  struct Case {
    std::string extra;
    std::string message;
  };
  std::ofstream(base + "/backwards.csv") << "#timestamp [ns]\n0\n100\n50\n150\n";
  std::ofstream(base + "/short.csv") << "0\n33000000\n";
  std::ofstream(base + "/words.csv") << "0\nsoon\n";
  std::ofstream(base + "/named.csv") << "#timestamp [ns],filename\n0,frame0.png\n1000,frame9.png\n";
  for (const Case& c : {Case{"", "no capture times: give --fps HZ or --timestamps CSV"},
                        Case{" --fps 30 --timestamps " + base + "/short.csv", "give one of them, not both"},
                        Case{" --timestamps " + base + "/backwards.csv", "backwards.csv line 4, column 1: time does not increase"},
                        Case{" --timestamps " + base + "/words.csv", "words.csv line 2, column 1: 'soon' is not a timestamp"},
                        Case{" --timestamps " + base + "/short.csv", "short.csv has only 2 timestamps"},
                        Case{" --fps -3", "a frame rate is positive"},
                        Case{" --fps nan", "a frame rate is positive and finite"},
                        Case{" --timestamps " + base + "/named.csv", "named.csv line 3, column 2: 'frame9.png' is not in"},
                        Case{" --fps 30 --bundle nonexistent", "nonexistent"}}) {
    const CliRun r = run(import + c.extra);
    EXPECT_EQ(r.exit_code, 2) << c.extra;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.extra << "\n" << r.err;
    EXPECT_FALSE(fs::exists(base + "/out")) << c.extra;
  }
  // A corrupt image midway: named, and what was written before it is removed.
  std::ofstream(base + "/images/frame2.png", std::ios::trunc) << "not a png";
  const CliRun corrupt = run(import + " --fps 30");
  EXPECT_EQ(corrupt.exit_code, 2);
  EXPECT_NE(corrupt.err.find("frame2.png"), std::string::npos) << corrupt.err;
  EXPECT_FALSE(fs::exists(base + "/out"));
  // Images of another size than the intrinsics say.
  fs::remove(base + "/images/frame2.png");
  const cv::Mat small(240, 320, CV_8UC1, cv::Scalar(100));
  cv::imwrite(base + "/images/frame9.png", small);
  const CliRun size = run(import + " --fps 30");
  EXPECT_EQ(size.exit_code, 2);
  EXPECT_NE(size.err.find("320×240 px"), std::string::npos) << size.err;
  EXPECT_FALSE(fs::exists(base + "/out"));
  // A replay of a camera-only dataset has no loop for a controller.
  fs::remove(base + "/images/frame9.png");
  ASSERT_EQ(run(import + " --fps 30").exit_code, 0);
  const CliRun controller = run("replay " + base + "/out --quiet --controller adaptive-tde --out " + base + "/r");
  EXPECT_EQ(controller.exit_code, 2);
  EXPECT_NE(controller.err.find("camera-only"), std::string::npos) << controller.err;
  EXPECT_FALSE(fs::exists(base + "/r"));
  fs::remove_all(base);
}


// A session paused for resistance replays exactly: the pauses are decided again from the recorded
// states and the torque the replay itself sends (which is the recorded one), tick for tick, so
// the would-be torque is the recorded one to the bit; the recording marks the pauses as events.
TEST(Cli, AReplayOfASessionPausedForResistanceReproducesItsPauses) {
  const std::string dir = fresh_dir("replay_paused");
  const CliRun sim = run("sim --quiet --exercise elbow-flexion-fast --subject s1-spastic --controller ctc --camera off "
                         "--out " + dir + "/sim --record " + dir + "/rec");
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  const std::string events = slurp(dir + "/rec/events/data.csv");
  ASSERT_NE(events.find("supervisor,paused (resistance)"), std::string::npos) << events;
  EXPECT_NE(events.find("supervisor,resumed"), std::string::npos) << events;
  const CliRun replay = run("replay " + dir + "/rec --quiet --out " + dir + "/replay");
  ASSERT_EQ(replay.exit_code, 0) << replay.err;
  const nlohmann::json m = nlohmann::json::parse(slurp(dir + "/replay/metrics.json"));
  EXPECT_EQ(m["replay"]["torque_rms_difference_nm"].get<double>(), 0.0);
  EXPECT_EQ(m["replay"]["ticks"], nlohmann::json::parse(slurp(dir + "/sim/metrics.json"))["ticks"]);
}

// A truth/ with no row at any capture time (one row, after the session): the figures it cannot
// give are null, not a zero error.
TEST(Cli, ReplayScoresNothingAgainstATruthThatMissesEveryCapture) {
  const std::string base = fresh_dir("cli_replay_truthless");
  fs::create_directories(base);
  const std::string data = base + "/data";
  fs::copy(kSample, data, fs::copy_options::recursive);
  std::istringstream truth(slurp(data + "/truth/data.csv"));
  std::string header, first;
  std::getline(truth, header);
  std::getline(truth, first);
  std::ofstream(data + "/truth/data.csv", std::ios::trunc)
      << header << "\n" << "60000000000" << first.substr(first.find(',')) << "\n";
  const CliRun r = run("replay " + data + " --recorded-measurements --quiet --out " + base + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json t = nlohmann::json::parse(slurp(base + "/out/metrics.json"))["replay"]["against_truth"];
  EXPECT_EQ(t["measurements_replayed"], 0);
  EXPECT_TRUE(t["position_error_rms_m"].is_null());
  EXPECT_TRUE(t["recorded_position_error_rms_m"].is_null());
  EXPECT_EQ(r.out.find("against the truth"), std::string::npos) << r.out;
  fs::remove_all(base);
}

// Each bad input to `replay`: one message naming file and line (or key), exit 2, and nothing in --out.
TEST(Cli, ReplayOfASpoiltDatasetNamesTheProblemAndWritesNothing) {
  const std::string base = fresh_dir("cli_replay_spoilt");
  fs::create_directories(base);
  struct Case {
    std::string name;
    std::function<void(const std::string&)> spoil;
    std::string message;
  };
  const auto first_image = [](const std::string& d) {
    std::istringstream rows(slurp(d + "/cam0/data.csv"));
    std::string line;
    std::getline(rows, line);
    std::getline(rows, line);
    return d + "/cam0/data/" + line.substr(line.find(',') + 1, line.rfind(',') - line.find(',') - 1);
  };
  const auto replace_in = [](const std::string& file, const std::string& from, const std::string& to) {
    std::string text = slurp(file);
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    std::ofstream(file, std::ios::trunc) << text;
  };
  // meta.yaml's `streams: {<stream>: {rows: N, ...}}` with N + delta.
  const auto add_to_rows = [](const std::string& d, const std::string& stream, long long delta) {
    std::string text = slurp(d + "/meta.yaml");
    const std::string key = stream + ": {rows: ";
    const std::size_t at = text.find(key);
    ASSERT_NE(at, std::string::npos) << key;
    const std::size_t from = at + key.size();
    const std::size_t to = text.find(',', from);
    text.replace(from, to - from, std::to_string(std::max(0LL, std::stoll(text.substr(from, to - from)) + delta)));
    std::ofstream(d + "/meta.yaml", std::ios::trunc) << text;
  };
  const std::vector<Case> cases = {
      {"corrupt-image", [&](const std::string& d) { std::ofstream(first_image(d), std::ios::trunc) << "not a png"; },
       ".png"},
      {"missing-image", [&](const std::string& d) { fs::remove(first_image(d)); }, "cam0/data.csv line 2"},
      {"unknown-key", [&](const std::string& d) { replace_in(d + "/meta.yaml", "seed:", "colour: red\nseed:"); },
       "colour"},
      {"version",
       [&](const std::string& d) { replace_in(d + "/meta.yaml", "exoservo.dataset/2", "exoservo.dataset/9"); },
       "exoservo.dataset/2 and exoservo.dataset/1 only"},
      {"backwards",
       [&](const std::string& d) {
         // The 20th measurement (line 21) arrives at 1 ns, before the 19th.
         std::string text = slurp(d + "/measurements/data.csv");
         std::size_t at = 0;
         for (int line = 1; line <= 20; ++line) {
           at = text.find('\n', at) + 1;
         }
         text.replace(at, text.find(',', at) - at, "1");
         std::ofstream(d + "/measurements/data.csv", std::ios::trunc) << text;
       },
       "measurements/data.csv line 21, column 1 (#timestamp [ns]): time goes backwards"},
      {"truncated-estimates",
       [&](const std::string& d) {
         const std::string text = slurp(d + "/estimates/data.csv");
         std::ofstream(d + "/estimates/data.csv", std::ios::trunc) << text.substr(0, text.size() / 2) << "\n1,2\n";
       },
       "estimates/data.csv line"},
      // A complete recording's rows are counted by meta.yaml (streams), which the replay holds
      // the streams to, both ways.
      {"more-rows-than-meta", [&](const std::string& d) { add_to_rows(d, "joints", -10); },
       "meta.yaml: streams says"},
      {"fewer-rows-than-meta",
       [&](const std::string& d) {
         add_to_rows(d, "joints", 10);
         add_to_rows(d, "estimates", 10);
       },
       "meta.yaml: streams says"},
      // The last 600 ticks (0.3 s) gone, the count kept: the rows end while the task still runs.
      {"cut-short",
       [&](const std::string& d) {
         for (const char* stream : {"joints", "estimates"}) {
           const std::string path = d + "/" + stream + "/data.csv";
           std::string text = slurp(path);
           std::size_t end = text.size() - 1;
           for (int k = 0; k < 600; ++k) {
             end = text.rfind('\n', end - 1);
           }
           std::ofstream(path, std::ios::trunc) << text.substr(0, end + 1);
         }
       },
       "joints/data.csv: fewer complete ticks than meta.yaml's streams says"},
      // A count that would size the replay's memory beyond anything the file holds.
      {"rows-beyond-the-file",
       [&](const std::string& d) {
         add_to_rows(d, "joints", 1'000'000'000'000);
         add_to_rows(d, "estimates", 1'000'000'000'000);
       },
       "were written, more than its data.csv"},
      {"no-rows", [&](const std::string& d) { add_to_rows(d, "joints", -1'000'000'000'000); },
       "meta.yaml: streams says no rows of joints were written"},
  };
  for (const Case& c : cases) {
    const std::string data = base + "/" + c.name;
    fs::copy(kSample, data, fs::copy_options::recursive);
    c.spoil(data);
    const CliRun r = run("replay " + data + " --quiet --out " + base + "/out-" + c.name);
    EXPECT_EQ(r.exit_code, 2) << c.name << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.name << "\n" << r.err;
    EXPECT_FALSE(fs::exists(base + "/out-" + c.name)) << c.name;
  }
  fs::remove_all(base);
}

}  // namespace
}  // namespace exoservo
