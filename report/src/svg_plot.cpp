#include "exoservo/report/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "exoservo/core/number_text.hpp"
#include "exoservo/report/html_report.hpp"

namespace exoservo::report {
namespace {

std::string fmt(double v, int precision = 4) {
  std::string text;
  core::append_significant(text, v, precision);  // printf's %.*g
  return text;
}

// Min/max decimation: each bucket contributes its extreme values in time order. A path keeps
// every n-th point (and the last), which keeps its shape in both coordinates.
void decimate(const Series& s, int max_points, bool path, std::vector<double>& x, std::vector<double>& y) {
  const std::size_t n = std::min(s.x.size(), s.y.size());
  const std::size_t buckets = static_cast<std::size_t>(std::max(1, max_points / 2));
  if (n <= 2 * buckets) {
    x.assign(s.x.begin(), s.x.begin() + static_cast<std::ptrdiff_t>(n));
    y.assign(s.y.begin(), s.y.begin() + static_cast<std::ptrdiff_t>(n));
    return;
  }
  if (path) {
    const std::size_t stride = (n + 2 * buckets - 1) / (2 * buckets);
    for (std::size_t i = 0; i < n; i += stride) {
      x.push_back(s.x[i]);
      y.push_back(s.y[i]);
    }
    x.push_back(s.x[n - 1]);
    y.push_back(s.y[n - 1]);
    return;
  }
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t lo = b * n / buckets;
    const std::size_t hi = std::max(lo + 1, (b + 1) * n / buckets);
    std::size_t i_min = lo;
    std::size_t i_max = lo;
    for (std::size_t i = lo; i < hi; ++i) {
      if (s.y[i] < s.y[i_min]) {
        i_min = i;
      }
      if (s.y[i] > s.y[i_max]) {
        i_max = i;
      }
    }
    const std::size_t first = std::min(i_min, i_max);
    const std::size_t second = std::max(i_min, i_max);
    x.push_back(s.x[first]);
    y.push_back(s.y[first]);
    if (second != first) {
      x.push_back(s.x[second]);
      y.push_back(s.y[second]);
    }
  }
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int count) {
  if (!(hi > lo)) {
    return {lo};
  }
  const double raw = (hi - lo) / std::max(1, count);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * magnitude >= raw) {
      step = m * magnitude;
      break;
    }
  }
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step) * step; t <= hi + 1e-9 * step; t += step) {
    ticks.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
  }
  return ticks;
}

std::string line_plot(const std::vector<Series>& series, const PlotOptions& o) {
  const double left = 64;
  const double right = 16;
  const double top = 28;
  const double bottom = 40;
  const double w = o.width - left - right;
  const double h = o.height - top - bottom;
  double x_lo = std::numeric_limits<double>::infinity();
  double x_hi = -x_lo;
  double y_lo = x_lo;
  double y_hi = -x_lo;
  std::vector<std::vector<double>> xs(series.size());
  std::vector<std::vector<double>> ys(series.size());
  for (std::size_t i = 0; i < series.size(); ++i) {
    decimate(series[i], o.max_points, o.path, xs[i], ys[i]);
    for (std::size_t k = 0; k < xs[i].size(); ++k) {
      if (std::isfinite(xs[i][k]) && std::isfinite(ys[i][k])) {
        x_lo = std::min(x_lo, xs[i][k]);
        x_hi = std::max(x_hi, xs[i][k]);
        y_lo = std::min(y_lo, ys[i][k]);
        y_hi = std::max(y_hi, ys[i][k]);
      }
    }
  }
  if (!std::isfinite(x_lo)) {
    x_lo = 0;
    x_hi = 1;
    y_lo = 0;
    y_hi = 1;
  }
  if (x_hi <= x_lo) {
    x_hi = x_lo + 1;
  }
  if (y_hi - y_lo < 1e-12 * std::max(1.0, std::abs(y_hi))) {
    y_lo -= 0.5 * std::max(1e-9, std::abs(y_lo));
    y_hi += 0.5 * std::max(1e-9, std::abs(y_hi));
  }
  const double pad = 0.05 * (y_hi - y_lo);
  y_lo -= pad;
  y_hi += pad;
  const auto px = [&](double x) { return left + (x - x_lo) / (x_hi - x_lo) * w; };
  const auto py = [&](double y) { return top + (y_hi - y) / (y_hi - y_lo) * h; };

  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(o.width) + "\" height=\"" +
                    std::to_string(o.height) + "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  svg += "<text x=\"" + fmt(left) + "\" y=\"16\" font-size=\"13\" font-weight=\"bold\">" + html_escape(o.title) +
         "</text>\n";
  svg += "<rect x=\"" + fmt(left) + "\" y=\"" + fmt(top) + "\" width=\"" + fmt(w) + "\" height=\"" + fmt(h) +
         "\" fill=\"none\" stroke=\"#999\"/>\n";
  for (double t : nice_ticks(x_lo, x_hi, 8)) {
    svg += "<line x1=\"" + fmt(px(t), 6) + "\" x2=\"" + fmt(px(t), 6) + "\" y1=\"" + fmt(top) + "\" y2=\"" +
           fmt(top + h) + "\" stroke=\"#eee\"/><text x=\"" + fmt(px(t), 6) + "\" y=\"" + fmt(top + h + 14) +
           "\" text-anchor=\"middle\">" + fmt(t) + "</text>\n";
  }
  for (double t : nice_ticks(y_lo, y_hi, 5)) {
    svg += "<line x1=\"" + fmt(left) + "\" x2=\"" + fmt(left + w) + "\" y1=\"" + fmt(py(t), 6) + "\" y2=\"" +
           fmt(py(t), 6) + "\" stroke=\"#eee\"/><text x=\"" + fmt(left - 6) + "\" y=\"" + fmt(py(t) + 4, 6) +
           "\" text-anchor=\"end\">" + fmt(t) + "</text>\n";
  }
  svg += "<text x=\"" + fmt(left + w / 2) + "\" y=\"" + fmt(o.height - 6) + "\" text-anchor=\"middle\">" +
         html_escape(o.x_label) + "</text>\n";
  svg += "<text transform=\"translate(14," + fmt(top + h / 2) + ") rotate(-90)\" text-anchor=\"middle\">" +
         html_escape(o.y_label) + "</text>\n";
  for (std::size_t i = 0; i < series.size(); ++i) {
    std::string points;
    for (std::size_t k = 0; k < xs[i].size(); ++k) {
      if (std::isfinite(xs[i][k]) && std::isfinite(ys[i][k])) {
        points += fmt(px(xs[i][k]), 6) + "," + fmt(py(ys[i][k]), 6) + " ";
      }
    }
    svg += "<polyline fill=\"none\" stroke-width=\"1.2\" stroke=\"" + html_escape(series[i].color) + "\"" +
           (series[i].dashed ? " stroke-dasharray=\"5,3\"" : "") + " points=\"" + points + "\"/>\n";
    const double legend_step =
        std::min(150.0, (w - 16.0) / static_cast<double>(std::max<std::size_t>(1, series.size())));
    const double lx = left + 8 + static_cast<double>(i) * legend_step;
    svg += "<line x1=\"" + fmt(lx) + "\" x2=\"" + fmt(lx + 18) + "\" y1=\"" + fmt(top + 10) + "\" y2=\"" +
           fmt(top + 10) + "\" stroke=\"" + html_escape(series[i].color) + "\" stroke-width=\"2\"" +
           (series[i].dashed ? " stroke-dasharray=\"5,3\"" : "") + "/><text x=\"" + fmt(lx + 22) + "\" y=\"" +
           fmt(top + 14) + "\">" + html_escape(series[i].label) + "</text>\n";
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace exoservo::report
