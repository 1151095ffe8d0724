// report.html: self-contained (inline SVG and CSS, no script, no network), with the panels of
// Rahman et al. Figs. 5–11 for each moving joint: reference against actual, tracking error,
// velocity and torque over time.
#pragma once

#include <string>

#include "exoservo/report/metrics.hpp"

namespace exoservo::report {

std::string html_report(const SessionView& log, const RunInfo& info, const Metrics& metrics);

/// Escapes &, <, >, " for HTML text and attributes.
std::string html_escape(const std::string& text);

}  // namespace exoservo::report
