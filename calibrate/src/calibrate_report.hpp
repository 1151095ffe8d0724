// report.html of a calibration: the figures as inline SVG, no script, no network.
#pragma once

#include <string>

namespace exoservo::calibration {
struct IntrinsicsResult;
}

namespace exoservo::calibrate {

/// Per-view reprojection error bars, the coverage map, the residual vectors, the parameters with
/// their standard deviations.
std::string intrinsics_report_html(const calibration::IntrinsicsResult& result, const std::string& input,
                                   const std::string& pattern);

}  // namespace exoservo::calibrate
