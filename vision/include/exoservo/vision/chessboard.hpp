// A printed chessboard calibration target, counted as OpenCV counts it: `cols` × `rows` inner
// corners (where four squares meet), squares of side `square` metres, a white margin of one square.
#pragma once

#include <string>
#include <vector>

#include "exoservo/core/types.hpp"

namespace exoservo::vision {

struct Chessboard {
  int cols = 0;         ///< inner corners along a row (x)
  int rows = 0;         ///< inner corners along a column (y)
  double square = 0.0;  ///< m

  /// The inner corners in the board frame (origin at the board's centre, x along a row, y down a
  /// column, z into the board), row by row: the order cv::findChessboardCorners reports them in.
  std::vector<core::Vector3> corners() const;
  /// Squares across (cols + 1) and down (rows + 1), the margin not counted.
  int squares_x() const noexcept { return cols + 1; }
  int squares_y() const noexcept { return rows + 1; }
  /// "" when usable (3 to 100 inner corners each way, a square between 0 and 1 m), else why not.
  std::string problem() const;
};

}  // namespace exoservo::vision
