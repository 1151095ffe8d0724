// A printed grid of AprilTags, the intrinsics calibration's other target (issue 12): `cols` × `rows`
// tags of one family, ids first_id, first_id + 1, … row by row, each `tag_size` metres across its
// black border, `spacing` metres of white between neighbouring borders. Grid frame: origin at the
// grid's centre, x along a row, y down a column, z into the page (the tags' own frames, apriltag's
// convention). Its file (YAML) is what `exoservo calibrate target` writes beside the SVG.
#pragma once

#include <string>

#include "exoservo/vision/tag_bundle.hpp"

namespace exoservo::vision {

struct TagGrid {
  std::string family = "36h11";
  int cols = 0;
  int rows = 0;
  double tag_size = 0.0;  ///< m, the black border's side
  double spacing = 0.0;   ///< m, white between two tags' black borders
  int first_id = 0;

  /// Every tag as a bundle member at its place in the grid frame (more than a cuff's 8 tags).
  TagBundle bundle() const;
  /// Half the grid's width and height, white margin of one spacing included, m.
  double half_width() const noexcept;
  double half_height() const noexcept;
  /// "" when printable and detectable, else why not (unknown family, ids beyond the family, a
  /// spacing narrower than the tags' white ring, sizes out of range).
  std::string problem() const;
};

/// Reads a grid file; a missing or bad field is a ConfigError naming it.
TagGrid load_tag_grid(const std::string& path);
/// The grid file's text.
std::string tag_grid_yaml(const TagGrid& grid);
/// A printable SVG at true size (millimetre units), the grid's parameters printed under it.
std::string tag_grid_svg(const TagGrid& grid);

}  // namespace exoservo::vision
