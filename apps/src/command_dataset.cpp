// exoservo dataset check|info|export|import|add-truth: a recorded dataset (datasets/README.md)
// checked, summarised, or its hand trajectory exported for standard trajectory tools; a video or a
// folder of images made into a camera-only dataset; a live run's recording given the truth that
// `robot-server --truth` logged.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <memory>

#include "commands.hpp"
#include "exoservo/replay/dataset_import.hpp"
#include "exoservo/datasets/add_truth.hpp"
#include "exoservo/datasets/reader.hpp"

namespace exoservo::apps {
namespace {

int run_check(const std::string& dir) {
  const datasets::CheckResult result = datasets::check_dataset(dir);
  for (const std::string& note : result.notes) {
    fmt::print("note: {}\n", note);
  }
  for (const std::string& problem : result.problems) {
    fmt::print(stderr, "exoservo: error: {}\n", problem);
  }
  if (!result.ok()) {
    fmt::print(stderr, "{}: {} problem(s)\n", dir, result.problems.size());
    return kExitBadInput;
  }
  fmt::print("{}: a valid {} dataset\n", dir, datasets::read_meta(dir).format);
  return kExitOk;
}

int run_info(const std::string& dir) {
  const datasets::DatasetSummary s = datasets::summarise(dir);
  fmt::print("{} — {} by exoservo {} ({}), {}, {:.1f} s, {:.2f} MB ({:.2f} MB per minute)\n", dir, s.meta.producer,
             s.meta.exoservo_version, s.meta.created_utc, s.meta.complete ? "complete" : "INCOMPLETE (not closed)",
             s.duration_s, static_cast<double>(s.bytes) / 1e6,
             s.duration_s > 0 ? static_cast<double>(s.bytes) / 1e6 / (s.duration_s / 60.0) : 0.0);
  fmt::print("  {:<13} {:>9} {:>10} {:>9} {:>6} {:>11} {:>9} {:>10}\n", "stream", "rows", "rate Hz", "span s", "gaps",
             "largest s", "dropped", "MB");
  for (const datasets::StreamSummary& r : s.streams) {
    fmt::print("  {:<13} {:>9} {:>10.2f} {:>9.2f} {:>6} {:>11.3f} {:>9} {:>10.2f}{}\n", r.stream, r.rows, r.rate_hz,
               datasets::from_ns(r.last_ns - r.first_ns), r.gaps, r.largest_gap_s, r.dropped,
               static_cast<double>(r.bytes) / 1e6, r.truncated_tail ? "  (truncated tail skipped)" : "");
  }
  std::string files;
  for (const auto& [role, text] : s.meta.files) {
    files += (files.empty() ? "" : ", ") + role;
  }
  fmt::print("  files kept in meta.yaml: {}\n", files.empty() ? "none" : files);
  return kExitOk;
}

int run_add_truth(const std::string& recording, const std::string& log) {
  const datasets::AddTruthResult r = datasets::add_truth(recording, log);
  fmt::print("{}/truth/: {} rows from {} (the robot's clock {:+.6f} s from the loop's; each tick's row at most "
             "{:.3f} ms away); true joints against the encoders: median {:.3f}°, p95 {:.3f}°, max {:.3f}°\n",
             recording, r.rows, log, r.robot_clock_offset_s, r.largest_time_difference_s * 1000.0,
             r.joint_difference_median_deg, r.joint_difference_p95_deg, r.joint_difference_max_deg);
  if (r.far_ticks > 0 || r.log_rows_dropped > 0) {
    fmt::print("  note: {} ticks fell in gaps of the log (no row within 1 ms: the server late{}); their truth is "
               "the nearest row\n",
               r.far_ticks, r.log_rows_dropped > 0 ? fmt::format(", or {} rows its writer dropped", r.log_rows_dropped) : "");
  }
  return kExitOk;
}

}  // namespace

Command add_dataset_command(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("dataset", "Check, summarise, export or import a dataset, or add a live run's truth");
  sub->require_subcommand(1);
  auto dir = std::make_shared<std::string>();
  auto tum = std::make_shared<std::string>();
  auto truth = std::make_shared<bool>(false);
  CLI::App* check = sub->add_subcommand("check", "Schema, monotonic time, images; a truncated tail is tolerated");
  check->add_option("DIR", *dir, "The dataset folder")->required();
  CLI::App* info = sub->add_subcommand("info", "Duration, rates, drops and gaps per stream, size");
  info->add_option("DIR", *dir, "The dataset folder")->required();
  CLI::App* exp = sub->add_subcommand("export", "The hand's pose in the camera frame as a TUM trajectory");
  exp->add_option("DIR", *dir, "The dataset folder")->required();
  exp->add_option("--tum", *tum, "Output file (t tx ty tz qx qy qz qw)")->required();
  exp->add_flag("--truth", *truth, "The simulator's true pose instead of the measured one");
  auto log = std::make_shared<std::string>();
  CLI::App* add_truth = sub->add_subcommand(
      "add-truth", "Give a `run --record` recording the true state a `robot-server --truth` logged (for scoring)");
  add_truth->add_option("RECORDING", *dir, "The run's dataset folder")->required();
  add_truth->add_option("TRUTH_LOG", *log, "The server's --truth folder")->required();
  auto import = std::make_shared<replay::ImportRequest>();
  auto quiet = std::make_shared<bool>(false);
  CLI::App* imp = sub->add_subcommand("import", "A camera-only dataset from a folder of images or a video file");
  imp->add_option("INPUT", import->input, "A folder of images (name order) or a video file")->required();
  imp->add_option("--intrinsics", import->intrinsics, "The camera's intrinsics, name (config/cameras/) or file (OpenCV YAML/XML or ROS camera_info)")
      ->required();
  imp->add_option("--out", import->out_dir, "The new dataset folder, new or empty")->required();
  imp->add_option("--fps", import->fps, "Frame rate: frame i captured at i / fps");
  imp->add_option("--timestamps", import->timestamps,
                  "CSV with one capture time per frame, integer ns in the first column ('#' lines skipped)");
  imp->add_option("--bundle", import->bundle, "Tag bundle name or file the replay tracks")->capture_default_str();
  imp->add_option("--tracker", import->tracker, "Detector settings name or file the replay uses")
      ->capture_default_str();
  imp->add_flag("--quiet", *quiet, "No progress");
  return {sub, [check, info, exp, imp, add_truth, dir, tum, truth, log, import, quiet]() {
            if (imp->parsed()) {
              replay::ImportRequest request = *import;
              request.show_progress = !*quiet;
              fmt::print("{}", replay::run_import(request));
              return kExitOk;
            }
            if (check->parsed()) {
              return run_check(*dir);
            }
            if (info->parsed()) {
              return run_info(*dir);
            }
            if (add_truth->parsed()) {
              return run_add_truth(*dir, *log);
            }
            datasets::export_tum(*dir, *tum, *truth);
            fmt::print("written: {}\n", *tum);
            return kExitOk;
          }};
}

}  // namespace exoservo::apps
