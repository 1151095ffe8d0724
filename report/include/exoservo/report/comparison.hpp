// The tables and the combined report of a grid of runs (`exoservo compare`): one row per run in
// markdown and JSON, seed 001's Table 4 (a block per exercise, a column group per controller), and
// an HTML page with each exercise's and subject's errors over time.
#pragma once

#include <string>
#include <vector>

#include "exoservo/report/metrics.hpp"

namespace exoservo::report {

/// One run of a grid as the comparison sees it.
struct ComparedRun {
  std::string exercise;  ///< as the grid named them
  std::string controller;
  std::string subject;
  std::string out_dir;   ///< the run's own files
  RunInfo info;
  Metrics metrics;
  /// Time and reference − true error (deg) of each moving joint, every tick; the hand's ‖x_d − x‖
  /// (mm, NaN before a reference), for the plots.
  std::vector<double> t;
  std::vector<std::vector<double>> moving_error_deg;
  std::vector<double> cartesian_error_mm;
};

std::string comparison_markdown(const std::vector<ComparedRun>& runs);
/// Seed 001's Table 4 over the Cartesian runs ("" when there are none).
std::string table4_markdown(const std::vector<ComparedRun>& runs, const std::vector<std::string>& exercises,
                            const std::vector<std::string>& controllers, const std::vector<std::string>& subjects);
/// `exoservo.comparison/1`.
std::string comparison_json(const std::vector<ComparedRun>& runs);
/// The combined report.html: the markdown table as HTML, links to each run's report, the plots.
std::string comparison_html(const std::vector<ComparedRun>& runs, const std::vector<std::string>& exercises,
                            const std::vector<std::string>& subjects, const std::string& markdown);

}  // namespace exoservo::report
