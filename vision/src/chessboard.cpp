#include "exoservo/vision/chessboard.hpp"

#include <cmath>

namespace exoservo::vision {

std::vector<core::Vector3> Chessboard::corners() const {
  std::vector<core::Vector3> p;
  p.reserve(static_cast<std::size_t>(cols * rows));
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      p.emplace_back((c - 0.5 * (cols - 1)) * square, (r - 0.5 * (rows - 1)) * square, 0.0);
    }
  }
  return p;
}

std::string Chessboard::problem() const {
  if (cols < 3 || rows < 3) {
    return "needs at least 3×3 inner corners (got " + std::to_string(cols) + "×" + std::to_string(rows) + ")";
  }
  if (cols > 100 || rows > 100) {
    return "more than 100 inner corners along a side";
  }
  if (!(std::isfinite(square) && square > 0.0 && square < 1.0)) {
    return "the square side must be between 0 and 1 m";
  }
  return "";
}

}  // namespace exoservo::vision
