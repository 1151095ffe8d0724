// exoservo dataset check|info|export: a recorded dataset (datasets/README.md) checked,
// summarised, or its hand trajectory exported for standard trajectory tools.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <memory>

#include "commands.hpp"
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
  fmt::print("{}: a valid {} dataset\n", dir, datasets::kFormat);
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

}  // namespace

Command add_dataset_command(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("dataset", "Check, summarise or export a recorded dataset");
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
  return {sub, [check, info, exp, dir, tum, truth]() {
            if (check->parsed()) {
              return run_check(*dir);
            }
            if (info->parsed()) {
              return run_info(*dir);
            }
            datasets::export_tum(*dir, *tum, *truth);
            fmt::print("written: {}\n", *tum);
            return kExitOk;
          }};
}

}  // namespace exoservo::apps
