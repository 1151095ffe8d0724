#include "exoservo/replay/replay_session.hpp"

#include <fmt/core.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <future>
#include <iterator>
#include <string>
#include <utility>
#include <vector>
#include <nlohmann/json.hpp>

#include "exoservo/core/statistics.hpp"
#include "exoservo/session/config_paths.hpp"
#include "exoservo/calibration/calibration_file.hpp"
#include "exoservo/control/controller_file.hpp"
#include "exoservo/control/session_loop.hpp"
#include "exoservo/core/error.hpp"
#include "exoservo/datasets/reader.hpp"
#include "exoservo/kinematics/robot_file.hpp"
#include "exoservo/report/html_report.hpp"
#include "exoservo/report/output_files.hpp"
#include "exoservo/report/svg_plot.hpp"
#include "exoservo/vision/camera_file.hpp"
#include "exoservo/vision/tag_bundle.hpp"
#include "exoservo/vision/tag_tracker.hpp"
#include "exoservo/session/progress_bar.hpp"
#include "replay_camera_only.hpp"
#include "replay_files.hpp"
#include "exoservo/replay/replay_pacer.hpp"
#include "exoservo/session/session.hpp"

namespace exoservo::replay {
namespace {

namespace fs = std::filesystem;
using datasets::from_ns;
using datasets::to_ns;

std::string replay_html(const std::string& dataset, const ReplayComparison& f, const nlohmann::ordered_json& replay) {
  std::string html = replay_html_head(dataset,
                                      "<b>Open loop</b>: the recorded motion drove the replay; the figures say what the "
                                      "estimators and the law would have done on it, not how the arm would have moved.",
                                      replay);
  const char* names[] = {"d_e", "d_w", "tool x", "tool y", "tool z"};
  std::vector<report::Series> gamma;
  for (int i = 0; i < 2; ++i) {
    std::vector<double> replayed, recorded;
    for (const auto& g : f.gamma) {
      replayed.push_back(g[static_cast<std::size_t>(i)] * 1000.0);
      recorded.push_back(g[static_cast<std::size_t>(i) + 5] * 1000.0);
    }
    gamma.push_back({std::string(names[i]) + " replayed", f.t, replayed, i == 0 ? "#1f77b4" : "#ff7f0e", false});
    gamma.push_back({std::string(names[i]) + " recorded", f.t, recorded, i == 0 ? "#1f77b4" : "#ff7f0e", true});
  }
  html += report::line_plot(gamma, {"γ̂ replayed (solid) against recorded (dashed)", "t (s)", "mm"});
  html += report::line_plot({{"max |Δγ̂|", f.t, f.gamma_diff_mm, "#d62728", false}},
                            {"γ̂ replayed minus recorded", "t (s)", "mm"});
  html += report::line_plot({{"‖τ_replayed − τ_recorded‖", f.t, f.torque_diff, "#2ca02c", false}},
                            {"Sent torque, would-be against recorded", "t (s)", "N·m"});
  if (!f.position_diff_t.empty()) {
    html += report::line_plot({{"‖Δx‖", f.position_diff_t, f.position_diff_mm, "#9467bd", false}},
                              {"Measured hand position, replayed minus recorded", "capture time (s)", "mm"});
  }
  return html + "</body></html>\n";
}

// The rows of `stream` to replay: those meta.yaml says the writer wrote, where the recording
// closed cleanly (bounded by what the file could hold: the count sizes the replay's memory), else
// the file's own, counted.
std::uint64_t rows_to_replay(const std::string& dataset, const datasets::DatasetMeta& meta, const char* stream,
                             const std::string& header) {
  const datasets::StreamCount* written = meta.complete ? datasets::stream_count(meta, stream) : nullptr;
  if (written == nullptr) {
    return datasets::count_rows(dataset, stream);
  }
  // A row has at least a character and a separator a column.
  const auto columns = static_cast<std::uintmax_t>(std::count(header.begin(), header.end(), ',') + 1);
  const std::uintmax_t bytes = fs::file_size(dataset + "/" + stream + "/data.csv");
  if (written->rows > bytes / (2 * columns)) {
    throw DatasetError(dataset + "/meta.yaml: streams says " + std::to_string(written->rows) + " rows of " + stream +
                       " were written, more than its data.csv (" + std::to_string(bytes) + " bytes) can hold");
  }
  return written->rows;
}

// What can be checked before the replay runs (headers, measurements, images), and the number of
// ticks to replay: the joints that have their estimates (a recording killed mid-write may hold a
// few joint rows whose estimates it never wrote).
std::uint64_t validate_streams(const std::string& dataset, const datasets::DatasetMeta& meta, bool images) {
  // The two 2 kHz streams are parsed once, during the replay (TickPrefetcher), and a bad row there
  // ends it with nothing written. Here their headers are checked, and their rows counted only
  // where meta.yaml does not say how many the writer wrote (a killed recording): a pass over every
  // row costs a tenth of the replay. The replay holds the streams to meta.yaml's count.
  { datasets::StreamReader<datasets::JointRow> header(dataset, datasets::kJoints); }
  { datasets::StreamReader<datasets::EstimateRow> header(dataset, datasets::kEstimates); }
  const std::uint64_t joints = rows_to_replay(dataset, meta, datasets::kJoints, datasets::joints_header_v1());
  const std::uint64_t estimates = rows_to_replay(dataset, meta, datasets::kEstimates, datasets::estimates_header());
  {
    datasets::StreamReader<datasets::MeasurementRow> r(dataset, datasets::kMeasurements);
    datasets::MeasurementRow row;
    while (r.next(row)) {
      if (to_ns(row.measurement.t_capture) > row.t_arrival_ns) {
        throw DatasetError(dataset + "/measurements/data.csv line " + std::to_string(r.line()) +
                           ": captured after it arrived");
      }
    }
  }
  if (images) {
    check_images_present(dataset);
  }
  const std::uint64_t ticks = std::min(joints, estimates);
  if (ticks == 0) {
    const char* empty = joints == 0 ? datasets::kJoints : datasets::kEstimates;
    throw DatasetError(dataset + (meta.complete && datasets::stream_count(meta, empty) != nullptr
                                      ? "/meta.yaml: streams says no rows of " + std::string(empty) +
                                            " were written: nothing to replay"
                                      : "/" + std::string(empty) + "/data.csv: no rows to replay"));
  }
  return ticks;
}

// After the loop: every row replayed and the count not reached, or the count reached with rows
// left, means the streams do not hold the ticks meta.yaml says were written (a count made by
// validate_streams always matches). A task that finished with rows left is no mismatch.
void check_ticks_replayed(const std::string& dataset, std::uint64_t counted, std::int64_t replayed, bool every_row) {
  if (every_row != (replayed == static_cast<std::int64_t>(counted))) {
    throw DatasetError(dataset + "/meta.yaml: streams says " + std::to_string(counted) +
                       " rows of joints and estimates were written, but their data.csv hold " +
                       (every_row ? std::to_string(replayed) + " whole ticks" : "more"));
  }
}

// The `replay` section of metrics.json (report/README.md).
nlohmann::ordered_json replay_section(const ReplayComparison& figures, const control::LoopStats& stats, double dt,
                                      bool tracked, bool complete) {
  const double duration = static_cast<double>(figures.ticks) * dt;
  nlohmann::ordered_json replay;
  replay["mode"] = tracked ? "tracker on the recorded images" : "estimators on the recorded measurements";
  replay["open_loop"] = true;
  replay["recording_complete"] = complete;
  replay["ticks"] = figures.ticks;
  replay["measurements"] = figures.measurements;
  replay["frames_tracked"] = figures.frames_tracked;
  // Of the frames tracked again (a blocked view's recorded "no tags" is replayed, not counted).
  replay["detection_rate"] =
      tracked ? (figures.frames_tracked > 0 ? static_cast<double>(figures.tracked_valid) / figures.frames_tracked : 0.0)
              : (figures.measurements > 0 ? static_cast<double>(figures.valid) / figures.measurements : 0.0);
  replay["measurements_compared"] = figures.compared;
  replay["status_differences"] = figures.status_differences;
  replay["max_position_difference_m"] = figures.max_position_difference_m;
  replay["max_rotation_difference_deg"] = figures.max_rotation_difference_deg;
  replay["gamma_hat_max_difference_m"] = figures.gamma_max_difference_m;
  replay["torque_rms_difference_nm"] =
      figures.ticks > 0 ? std::sqrt(figures.torque_sq / static_cast<double>(figures.ticks)) : 0.0;
  replay["real_time_factor"] = stats.wall_seconds > 0 ? duration / stats.wall_seconds : 0.0;
  // The tick body's own wall time bounds the factor at dt / tick: the rest is the pacer's.
  replay["tick_us_median"] = core::median(stats.tick_us);
  return replay;
}

// `replay.against_truth`: null, not 0, where no measurement met a truth row (a figure of nothing
// is not a zero error).
nlohmann::ordered_json against_truth(const ReplayComparison& figures) {
  const ReplayComparison::AgainstTruth& t = figures.truth;
  const nlohmann::ordered_json none;
  const auto rms = [&](double sq, std::uint64_t n) {
    return n > 0 ? nlohmann::ordered_json(std::sqrt(sq / static_cast<double>(n))) : none;
  };
  nlohmann::ordered_json truth;
  truth["what"] = "valid measurements against the true hand pose in the true camera frame; final γ̂ minus the true parameters";
  truth["measurements_replayed"] = t.replayed;
  truth["position_error_rms_m"] = rms(t.replayed_sq, t.replayed);
  truth["position_error_max_m"] = t.replayed > 0 ? nlohmann::ordered_json(t.replayed_max_m) : none;
  truth["rotation_error_max_deg"] = t.replayed > 0 ? nlohmann::ordered_json(t.replayed_rotation_max_deg) : none;
  truth["recorded_position_error_rms_m"] = rms(t.recorded_sq, t.recorded);
  std::vector<double> replayed_error, recorded_error;
  for (std::size_t i = 0; i < 5; ++i) {
    replayed_error.push_back(figures.gamma_last[i] - t.gamma_true[i]);
    recorded_error.push_back(figures.gamma_last[i + 5] - t.gamma_true[i]);
  }
  truth["gamma_hat_final_error_m"] = replayed_error;
  truth["recorded_gamma_hat_final_error_m"] = recorded_error;
  return truth;
}

}  // namespace

ReplayOutcome run_replay(const ReplayRequest& request) {
  // Everything read and checked before --out is touched.
  const datasets::DatasetMeta meta = datasets::read_meta(request.dataset);
  report::check_new_or_empty(request.out_dir, "--out");
  if (meta.producer == "import") {
    return replay_camera_only(request, datasets::ExtractedFiles(request.dataset, meta));
  }
  if (meta.producer == "robot-server") {
    throw InputError(request.dataset + ": a robot server's truth log, no session to replay: add it to the run's "
                     "recording (exoservo dataset add-truth RECORDING " + request.dataset + ") and replay that");
  }
  const bool has_images = datasets::has_stream(request.dataset, datasets::kCamera) && !request.recorded_measurements;
  for (const auto& [option, value] : {std::pair<const char*, const std::string&>{"--tracker", request.tracker},
                                      {"--intrinsics", request.intrinsics},
                                      {"--bundle", request.bundle}}) {
    if (!has_images && !value.empty()) {
      throw InputError(std::string(option) + ": " +
                       (request.recorded_measurements
                            ? std::string("--recorded-measurements replays the recorded measurements: no tracker runs")
                            : request.dataset +
                                  " has no images (cam0/) to track again: it was recorded with the ideal camera; "
                                  "replay it without " + option + " to run the estimators on its recorded measurements"));
    }
  }
  if (!datasets::has_stream(request.dataset, datasets::kEstimates)) {
    throw DatasetError(request.dataset + ": no estimates/ stream to compare the replay with");
  }
  // The streams are checked (a killed recording's rows counted) on a thread of their own while this
  // one loads the session's files. Setup's own errors still come first: the check's are rethrown
  // only where it is taken.
  std::future<std::uint64_t> counted = std::async(std::launch::async, [&request, &meta, has_images] {
    return validate_streams(request.dataset, meta, has_images);
  });
  const datasets::ExtractedFiles files(request.dataset, meta);
  // The session as it was recorded, from the dataset's copies of its files: the calibration the
  // loop used (or --calibration, its corrections applied to the nominal model), the law (or
  // --controller). The tracker's lens: --intrinsics, else the dataset's copy, unless a
  // --calibration brings its own (load_session's rule: the session copy's intrinsics is the
  // dataset's copy too).
  session::SessionRequest session_request;
  session_request.robot = files.path("robot");
  session_request.exercise = files.path("exercise");
  session_request.controller =
      request.controller.empty() ? files.path("controller") : session::resolve_config_file("controllers", request.controller);
  session_request.subject = files.path("subject");
  session_request.calibration = request.calibration.empty() ? files.path("calibration") : request.calibration;
  session_request.intrinsics = request.intrinsics.empty() && request.calibration.empty() && files.has("intrinsics")
                                   ? files.path("intrinsics")
                                   : request.intrinsics;
  session::LoadedSession loaded = [&] {
    try {
      session_request.config = files.self_contained_session();
      return session::load_session(session_request);
    } catch (const YAML::Exception& e) {
      throw DatasetError(request.dataset + "/meta.yaml: the session copy does not parse: " + e.what());
    }
  }();
  const control::LoopConfig& config = loaded.file.loop;
  const core::Isometry3& T_base_cam = loaded.T_base_cam();
  const std::unique_ptr<vision::TagTracker> tracker = has_images ? make_tracker(request, files, loaded.lens) : nullptr;
  const std::uint64_t ticks = counted.get();

  control::SessionTick tick = session::make_session_tick(loaded.loop, std::move(loaded.controller), T_base_cam);
  ReplayClock clock;
  ReplayDriver driver;
  core::MeasurementMailbox mailbox;
  control::SessionLog log;
  ReplayComparison figures;
  figures.stride = static_cast<std::size_t>(control::log_stride(config));
  figures.reserve_series(ticks);
  ReplayLog log_csv(static_cast<std::size_t>(ticks) / figures.stride + 1);
  ReplayPacer pacer(request.dataset, config.dt, clock, driver, mailbox, tracker.get(), figures, log_csv);
  pacer.start();
  session::ProgressBar bar(fmt::format("replay {}", fs::path(request.dataset).filename().string()), request.show_progress);
  const control::LoopStats stats = control::run_session_loop(tick, {clock, driver, mailbox, log, pacer},
                                                             static_cast<std::int64_t>(ticks),
                                                             [&bar](double f) { bar.update(f); });
  bar.finish();
  check_ticks_replayed(request.dataset, ticks, stats.ticks, pacer.recording_ended());

  const double duration = static_cast<double>(figures.ticks) * config.dt;
  nlohmann::ordered_json replay = replay_section(figures, stats, config.dt, has_images, meta.complete);
  if (figures.truth.any) {
    replay["against_truth"] = against_truth(figures);
  }
  nlohmann::ordered_json j;
  j["schema"] = "exoservo.metrics/1";
  j["dataset"] = request.dataset;
  j["duration_s"] = duration;
  j["replay"] = replay;
  if (figures.ticks > 0) {
    const auto& last = figures.gamma_last;
    j["gamma_hat_final"] = std::vector<double>(last.begin(), last.begin() + 5);
    j["gamma_hat_final_recorded"] = std::vector<double>(last.begin() + 5, last.end());
  }
  j["timing"] = {{"wall_s", stats.wall_seconds}};

  // log.csv was printed while the replay ran; the report is drawn while its last rows are.
  std::future<std::string> html =
      std::async(std::launch::async, [&] { return replay_html(request.dataset, figures, replay); });
  std::vector<std::pair<std::string, std::string>> outputs;
  outputs.emplace_back(request.out_dir + "/log.csv", log_csv.finish());
  outputs.emplace_back(request.out_dir + "/report.html", html.get());
  outputs.emplace_back(request.out_dir + "/metrics.json", j.dump(2) + "\n");
  report::prepare_output_dir(request.out_dir);  // only now: a replay that failed left nothing there
  report::write_files_together(outputs);
  return {j.dump(2) + "\n"};
}

}  // namespace exoservo::replay
