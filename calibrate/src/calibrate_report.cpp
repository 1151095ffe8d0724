#include "calibrate_report.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "exoservo/calibration/intrinsics.hpp"
#include "exoservo/report/html_report.hpp"

namespace exoservo::calibrate {
namespace {

using report::html_escape;

// Per-view RMS as bars; views not used in grey, with why in their tooltip.
std::string view_bars(const calibration::IntrinsicsResult& r) {
  const int w = 760;
  const int h = 220;
  const int left = 50;
  const int bottom = 30;
  double top_px = 0.0;
  for (const calibration::ViewFit& v : r.views) {
    top_px = std::max(top_px, v.rms_px);
  }
  top_px = top_px > 0 ? top_px * 1.1 : 1.0;
  const double bar = static_cast<double>(w - left - 10) / std::max<std::size_t>(1, r.views.size());
  std::string s = fmt::format("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\">", w, h);
  s += fmt::format("<text x=\"{}\" y=\"14\" font-size=\"13\">Reprojection RMS per view (px); grey: not used</text>", left);
  for (std::size_t i = 0; i < r.views.size(); ++i) {
    const calibration::ViewFit& v = r.views[i];
    const double bh = (h - bottom - 20) * (v.used ? v.rms_px : top_px / 1.1) / top_px;
    s += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"{}\"><title>{}: {}</title></rect>",
                     left + i * bar, h - bottom - bh, std::max(1.0, bar - 1.0), bh, v.used ? "#1f77b4" : "#cccccc",
                     html_escape(v.name), v.used ? fmt::format("{:.3f} px, tilt {:.0f}°", v.rms_px, v.tilt_deg)
                                                 : html_escape(v.rejected));
  }
  for (int k = 0; k <= 4; ++k) {
    const double value = top_px * k / 4.0;
    const double y = h - bottom - (h - bottom - 20) * k / 4.0;
    s += fmt::format("<text x=\"4\" y=\"{:.1f}\" font-size=\"11\">{:.3g}</text>", y + 4, value);
    s += fmt::format("<line x1=\"{}\" x2=\"{}\" y1=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"#eee\"/>", left, w - 10, y, y);
  }
  return s + "</svg>\n";
}

// The image, its coverage grid shaded by the points seen in each cell, and every used point's
// residual drawn as a vector, magnified.
std::string image_map(const calibration::IntrinsicsResult& r, bool residuals) {
  const double scale = 700.0 / r.camera.width;
  const int w = static_cast<int>(r.camera.width * scale);
  const int h = static_cast<int>(r.camera.height * scale);
  std::string s = fmt::format("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\">", w + 2, h + 2);
  s += fmt::format("<rect x=\"1\" y=\"1\" width=\"{}\" height=\"{}\" fill=\"white\" stroke=\"black\"/>", w, h);
  int most = 1;
  for (int n : r.coverage) {
    most = std::max(most, n);
  }
  const double cw = static_cast<double>(w) / r.coverage_cols;
  const double ch = static_cast<double>(h) / r.coverage_rows;
  double magnify = 1.0;
  if (residuals) {
    double largest = 1e-9;
    for (const calibration::ViewFit& v : r.views) {
      for (const core::Vector2& e : v.residuals) {
        largest = std::max(largest, e.norm());
      }
    }
    magnify = 0.5 * std::min(cw, ch) / (largest * scale);  // the largest residual spans half a cell
  }
  for (int gy = 0; gy < r.coverage_rows; ++gy) {
    for (int gx = 0; gx < r.coverage_cols; ++gx) {
      const int n = r.coverage[static_cast<std::size_t>(gy * r.coverage_cols + gx)];
      const double shade = residuals ? 0.0 : static_cast<double>(n) / most;
      s += fmt::format(
          "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"{}\" fill-opacity=\"{:.2f}\" "
          "stroke=\"#999\"><title>{} points</title></rect>",
          1 + gx * cw, 1 + gy * ch, cw, ch, n == 0 && !residuals ? "#d62728" : "#2ca02c", n == 0 && !residuals ? 0.25 : shade,
          n);
    }
  }
  if (residuals) {
    for (const calibration::ViewFit& v : r.views) {
      if (!v.used) {
        continue;
      }
      for (std::size_t k = 0; k < v.residuals.size(); ++k) {
        const double x = 1 + v.pixels[k].x() * scale;
        const double y = 1 + v.pixels[k].y() * scale;
        s += fmt::format("<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"#1f77b4\"/>", x, y,
                         x + v.residuals[k].x() * scale * magnify, y + v.residuals[k].y() * scale * magnify);
      }
    }
    s += fmt::format("<text x=\"8\" y=\"{}\" font-size=\"12\">residuals magnified {:.0f}×</text>", h - 6, magnify);
  }
  return s + "</svg>\n";
}

}  // namespace

std::string intrinsics_report_html(const calibration::IntrinsicsResult& r, const std::string& input,
                                   const std::string& pattern) {
  std::string html =
      "<!doctype html><html><head><meta charset=\"utf-8\"><title>exoservo intrinsics</title><style>body{font-family:"
      "sans-serif;margin:2em;max-width:1100px}td,th{padding:2px 8px;text-align:left}</style></head><body>\n";
  html += "<h1>Intrinsics of " + html_escape(input) + "</h1>\n";
  html += fmt::format("<p>Pattern {}, model {}; {} views used of {}, {} points; reprojection RMS {:.3f} px; corners "
                      "in {:.0f} % of the image's {}×{} cells; tilts {:.0f}–{:.0f}°.</p>\n",
                      html_escape(pattern), calibration::to_string(r.model), r.used_views, r.views.size(), r.points,
                      r.rms_px, 100.0 * r.coverage_fraction, r.coverage_cols, r.coverage_rows, r.tilt_min_deg,
                      r.tilt_max_deg);
  const std::array<double, 10> p = calibration::lens_parameters(r.camera);
  html += "<table><tr><th>parameter</th><th>value</th><th>σ</th></tr>";
  for (std::size_t i = 0; i < p.size(); ++i) {
    html += fmt::format("<tr><td>{}</td><td>{:.8g}</td><td>{}</td></tr>", calibration::kIntrinsicNames[i], p[i],
                        r.sigma[i] > 0 ? fmt::format("{:.2g}", r.sigma[i]) : "held");
  }
  html += "</table>\n<h2>Views</h2>\n" + view_bars(r);
  html += "<h2>Coverage</h2>\n<p>Points seen per cell (red: none; distortion is learnt where the corners reach).</p>\n" +
          image_map(r, false);
  html += "<h2>Residuals</h2>\n<p>Detected minus projected, at each point: a pattern in the arrows is a model "
          "the data disagrees with; noise is random.</p>\n" + image_map(r, true);
  return html + "</body></html>\n";
}

}  // namespace exoservo::calibrate
