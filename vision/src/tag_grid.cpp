#include "exoservo/vision/tag_grid.hpp"

#include <cmath>
#include <cstdio>

#include "exoservo/core/config_node.hpp"
#include "exoservo/core/error.hpp"
#include "exoservo/core/number_text.hpp"
#include "tag_family.hpp"

namespace exoservo::vision {
namespace {

std::string number(double v) {
  std::string s;
  core::append_number(s, v);
  return s;
}

double pitch(const TagGrid& g) { return g.tag_size + g.spacing; }

}  // namespace

TagBundle TagGrid::bundle() const {
  TagBundle b;
  b.name = "tag grid " + std::to_string(cols) + "×" + std::to_string(rows);
  b.family = family;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      BundleTag t;
      t.id = first_id + r * cols + c;
      t.size = tag_size;
      t.T_ee_tag.translation() = core::Vector3((c - 0.5 * (cols - 1)) * pitch(*this), (r - 0.5 * (rows - 1)) * pitch(*this), 0.0);
      b.tags.push_back(t);
    }
  }
  return b;
}

double TagGrid::half_width() const noexcept { return 0.5 * (cols * tag_size + (cols + 1) * spacing); }
double TagGrid::half_height() const noexcept { return 0.5 * (rows * tag_size + (rows + 1) * spacing); }

std::string TagGrid::problem() const {
  if (!known_family(family)) {
    return "unknown tag family '" + family + "' (known: 36h11, 25h9, 16h5, circle21h7)";
  }
  if (cols < 2 || rows < 2 || cols > 30 || rows > 30) {
    return "the grid needs 2 to 30 tags each way (got " + std::to_string(cols) + "×" + std::to_string(rows) + ")";
  }
  if (!(tag_size >= 0.005 && tag_size <= 1.0)) {
    return "the tag size must be 5 mm to 1 m";
  }
  const TagPattern p = tag_pattern(family, 0);
  const double ring = tag_size * (p.total_width - p.width_at_border) / p.width_at_border;  // both sides
  if (!(spacing >= ring && spacing <= 2.0 * tag_size)) {
    return "the spacing must be at least the tags' white ring (" + number(ring) + " m for " + number(tag_size) +
           " m tags) and at most twice the tag size";
  }
  const int codes = family_codes(family);
  if (first_id < 0 || first_id + cols * rows > codes) {
    return "ids " + std::to_string(first_id) + "…" + std::to_string(first_id + cols * rows - 1) + " are not all in " +
           family + " (0.." + std::to_string(codes - 1) + ")";
  }
  return "";
}

TagGrid load_tag_grid(const std::string& path) {
  const core::ConfigNode root = core::ConfigNode::load_file(path);
  root.allow_only({"family", "cols", "rows", "tag_size_m", "spacing_m", "first_id"});
  TagGrid g;
  g.family = root.at("family").as_string();
  g.cols = root.at("cols").as_int_in(2, 30);
  g.rows = root.at("rows").as_int_in(2, 30);
  g.tag_size = root.at("tag_size_m").as_double_in(0.005, 1.0);
  g.spacing = root.at("spacing_m").as_double_in(0.0, 2.0);
  g.first_id = root.at("first_id").as_int_in(0, 100000);
  if (const std::string why = g.problem(); !why.empty()) {
    throw ConfigError(path, root.line(), "", "", why);
  }
  return g;
}

std::string tag_grid_yaml(const TagGrid& g) {
  return "# exoservo tag grid (exoservo calibrate target; docs/calibration.md): tags row by row from first_id,\n"
         "# tag_size_m across the black border, spacing_m of white between borders.\n"
         "family: " + g.family + "\ncols: " + std::to_string(g.cols) + "\nrows: " + std::to_string(g.rows) +
         "\ntag_size_m: " + number(g.tag_size) + "\nspacing_m: " + number(g.spacing) +
         "\nfirst_id: " + std::to_string(g.first_id) + "\n";
}

std::string tag_grid_svg(const TagGrid& g) {
  const double mm = 1000.0;
  const double width = 2.0 * g.half_width() * mm;
  const double height = 2.0 * g.half_height() * mm;
  const double caption = 12.0;
  char head[256];
  std::snprintf(head, sizeof head,
                "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.3fmm\" height=\"%.3fmm\" viewBox=\"0 0 %.3f %.3f\">\n",
                width, height + caption, width, height + caption);
  std::string s = head;
  s += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  for (const BundleTag& tag : g.bundle().tags) {
    const TagPattern p = tag_pattern(g.family, tag.id);
    const double cell = tag.size / p.width_at_border * mm;
    const double x0 = (tag.T_ee_tag.translation().x() + g.half_width()) * mm - 0.5 * p.total_width * cell;
    const double y0 = (tag.T_ee_tag.translation().y() + g.half_height()) * mm - 0.5 * p.total_width * cell;
    for (int y = 0; y < p.total_width; ++y) {
      for (int x = 0; x < p.total_width; ++x) {
        if (p.cells[static_cast<std::size_t>(y * p.total_width + x)] == 0) {
          char rect[160];
          // Each black cell a square, overlapping its neighbours by a hair so no seams print.
          std::snprintf(rect, sizeof rect, "<rect x=\"%.4f\" y=\"%.4f\" width=\"%.4f\" height=\"%.4f\"/>\n",
                        x0 + x * cell, y0 + y * cell, cell + 0.01, cell + 0.01);
          s += rect;
        }
      }
    }
  }
  char text[320];
  std::snprintf(text, sizeof text,
                "<text x=\"2\" y=\"%.3f\" font-family=\"sans-serif\" font-size=\"4\">exoservo tag grid: %s, %d×%d "
                "tags from id %d, %.1f mm each (measure the black square after printing at 100 %%), %.1f mm apart</text>\n",
                height + 8.0, g.family.c_str(), g.cols, g.rows, g.first_id, g.tag_size * mm, g.spacing * mm);
  s += text;
  return s + "</svg>\n";
}

}  // namespace exoservo::vision
