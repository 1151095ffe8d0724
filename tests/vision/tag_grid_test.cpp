#include "exoservo/vision/tag_grid.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <opencv2/imgproc.hpp>
#include <cstdio>

#include "exoservo/core/error.hpp"
#include "exoservo/vision/tag_tracker.hpp"

namespace exoservo::vision {
namespace {

// The printed target, rasterised from its SVG at 4 px/mm by drawing its rectangles, is read back
// by the tag detector: every id, at its place, at the printed size.
TEST(TagGrid, ThePrintedSvgIsDetectedTagByTagAtItsPlace) {
  TagGrid grid;
  grid.cols = 5;
  grid.rows = 3;
  grid.tag_size = 0.03;
  grid.spacing = 0.01;
  grid.first_id = 7;
  ASSERT_EQ(grid.problem(), "");
  const std::string svg = tag_grid_svg(grid);
  const double px_per_mm = 4.0;
  const int width = static_cast<int>(2.0 * grid.half_width() * 1000.0 * px_per_mm);
  const int height = static_cast<int>(2.0 * grid.half_height() * 1000.0 * px_per_mm);
  cv::Mat page(height, width, CV_8UC1, cv::Scalar(255));
  // Each black cell is `<rect x=".." y=".." width=".." height=".."/>` (read without std::regex,
  // which GCC 12's -Wmaybe-uninitialized trips over under the sanitizers).
  int rects = 0;
  for (std::size_t at = svg.find("<rect x="); at != std::string::npos; at = svg.find("<rect x=", at + 1), ++rects) {
    double x = 0.0;
    double y = 0.0;
    double w = 0.0;
    double h = 0.0;
    ASSERT_EQ(std::sscanf(svg.c_str() + at, "<rect x=\"%lf\" y=\"%lf\" width=\"%lf\" height=\"%lf\"", &x, &y, &w, &h), 4);
    x *= px_per_mm;
    y *= px_per_mm;
    w *= px_per_mm;
    h *= px_per_mm;
    cv::rectangle(page, cv::Point(static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y))),
                  cv::Point(static_cast<int>(std::lround(x + w)) - 1, static_cast<int>(std::lround(y + h)) - 1),
                  cv::Scalar(0), cv::FILLED);
  }
  ASSERT_GT(rects, 15 * 28);  // at least each 36h11 tag's black border: 28 cells of its 8×8 square
  EXPECT_NE(svg.find("width=\"" + std::to_string(2.0 * grid.half_width() * 1000.0).substr(0, 5)), std::string::npos);

  CameraModel flat;  // a camera that sees the page face-on, a pixel per pixel
  flat.width = width;
  flat.height = height;
  flat.fx = flat.fy = 1000.0;
  flat.cx = 0.5 * width;
  flat.cy = 0.5 * height;
  TagTracker tracker(flat, single_tag_bundle(grid.first_id, grid.tag_size, grid.family));
  Frame frame;
  frame.image.width = width;
  frame.image.height = height;
  frame.image.channels = 1;
  frame.image.data.assign(page.data, page.data + page.total());
  std::map<int, core::Vector2> centre;
  for (const core::TagObservation& tag : tracker.detect_all(frame, grid.tag_size)) {
    centre[tag.id] = 0.25 * (tag.corners[0] + tag.corners[1] + tag.corners[2] + tag.corners[3]);
    EXPECT_NEAR((tag.corners[0] - tag.corners[1]).norm(), grid.tag_size * 1000.0 * px_per_mm, 1.5) << tag.id;
  }
  ASSERT_EQ(centre.size(), 15u);
  for (const BundleTag& t : grid.bundle().tags) {
    ASSERT_EQ(centre.count(t.id), 1u) << t.id;
    const core::Vector2 expected((t.T_ee_tag.translation().x() + grid.half_width()) * 1000.0 * px_per_mm,
                                 (t.T_ee_tag.translation().y() + grid.half_height()) * 1000.0 * px_per_mm);
    EXPECT_LT((centre[t.id] - expected).norm(), 1.5) << t.id;
  }
}

TEST(TagGrid, TheFileReadsBackAndBadGridsAreNamed) {
  TagGrid grid;
  grid.cols = 6;
  grid.rows = 4;
  grid.tag_size = 0.04;
  grid.spacing = 0.01;
  const std::string path = ::testing::TempDir() + "/grid.yaml";
  std::ofstream(path) << tag_grid_yaml(grid);
  const TagGrid back = load_tag_grid(path);
  EXPECT_EQ(back.cols, 6);
  EXPECT_EQ(back.tag_size, 0.04);
  EXPECT_EQ(back.family, "36h11");
  TagGrid narrow = grid;
  narrow.spacing = 0.005;  // under the 36h11 ring (a quarter of the tag)
  EXPECT_NE(narrow.problem().find("white ring"), std::string::npos);
  TagGrid too_many = grid;
  too_many.first_id = 580;
  EXPECT_NE(too_many.problem().find("not all in"), std::string::npos);
  std::ofstream(path) << tag_grid_yaml(grid) << "colour: red\n";
  EXPECT_THROW(load_tag_grid(path), ConfigError);
}

}  // namespace
}  // namespace exoservo::vision
