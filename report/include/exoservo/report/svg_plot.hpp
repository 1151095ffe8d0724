// Minimal line plots as inline SVG, so report.html needs no network and no script.
#pragma once

#include <string>
#include <vector>

namespace exoservo::report {

struct Series {
  std::string label;
  std::vector<double> x;
  std::vector<double> y;
  std::string color;  ///< CSS colour
  bool dashed = false;
};

struct PlotOptions {
  std::string title;
  std::string x_label;
  std::string y_label;
  int width = 760;
  int height = 240;
  /// Long series are reduced to this many buckets, keeping each bucket's minimum and maximum so
  /// peaks (the tracking-error maxima) survive.
  int max_points = 1200;
  /// A path (x is not time): reduce by keeping every n-th point instead of bucket extremes.
  bool path = false;
};

std::string line_plot(const std::vector<Series>& series, const PlotOptions& options);

/// Round axis ticks covering [lo, hi] (about `count` of them).
std::vector<double> nice_ticks(double lo, double hi, int count);

}  // namespace exoservo::report
