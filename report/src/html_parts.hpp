// Pieces shared by the report's page and its panels (private to the report module).
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "exoservo/report/metrics.hpp"

namespace exoservo::report::html {

inline constexpr double kRadToDeg = 180.0 / core::kPi;
inline constexpr const char* kReference = "#d62728";  // red, as in the papers' figures
inline constexpr const char* kActual = "#2ca02c";     // green
inline constexpr const char* kOther = "#1f77b4";
/// One colour per joint (or parameter), distinguishable in print.
inline constexpr const char* kPalette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2"};

/// Fixed-point with `decimals` digits, or %g with that many significant digits when decimals < 0.
/// A value that rounds to zero prints without a sign ("0.0", not "-0.0").
inline std::string num(double v, int decimals = 3) {
  char buf[40];
  if (decimals >= 0) {
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  } else {
    std::snprintf(buf, sizeof buf, "%.*g", -decimals, v);
  }
  const std::string text = buf;
  const bool zero = text.find_first_not_of("-0.") == std::string::npos;
  return zero && text.front() == '-' ? text.substr(1) : text;
}

/// f(sample) for every sample that `keep` accepts.
template <typename F, typename K>
std::vector<double> column_if(const SessionView& log, F&& f, K&& keep) {
  std::vector<double> out;
  out.reserve(log.size());
  for (const Row s : log) {
    if (keep(s)) {
      out.push_back(f(s));
    }
  }
  return out;
}

template <typename F>
std::vector<double> column(const SessionView& log, F&& f) {
  return column_if(log, std::forward<F>(f), [](const Row) { return true; });
}

/// The panels of Brahmi et al. Figs. 4–7 for a Cartesian session, with their summary table.
std::string cartesian_sections(const SessionView& log, const RunInfo& info, const Metrics& m);

}  // namespace exoservo::report::html
