#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "exoservo/calibration/intrinsics.hpp"
#include "exoservo/core/error.hpp"

namespace exoservo::calibration {

ViewDetections detect_chessboard(const vision::Image& image, const vision::Chessboard& board,
                                 const std::string& name) {
  if (const std::string why = image.problem(); !why.empty()) {
    throw InputError(name + ": " + why);
  }
  const vision::Image gray_image = vision::to_gray(image);
  // A header over the image's buffer: findChessboardCorners and cornerSubPix only read it.
  const cv::Mat gray(gray_image.height, gray_image.width, CV_8UC1, const_cast<std::uint8_t*>(gray_image.data.data()));
  ViewDetections d;
  d.name = name;
  std::vector<cv::Point2f> corners;
  const cv::Size pattern(board.cols, board.rows);
  if (!cv::findChessboardCorners(gray, pattern, corners, cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE)) {
    return d;
  }
  // The refinement window: half the smallest distance between neighbouring corners, so it never
  // reaches the next corner (at most 11×11 px, OpenCV's usual).
  double spacing = 1e9;
  for (int r = 0; r < board.rows; ++r) {
    for (int c = 0; c + 1 < board.cols; ++c) {
      spacing = std::min(spacing, static_cast<double>(cv::norm(corners[static_cast<std::size_t>(r * board.cols + c)] -
                                                               corners[static_cast<std::size_t>(r * board.cols + c + 1)])));
    }
  }
  const int half_window = std::max(2, std::min(5, static_cast<int>(spacing / 2.0) - 1));
  cv::cornerSubPix(gray, corners, cv::Size(half_window, half_window), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, 40, 0.001));
  const std::vector<core::Vector3> points = board.corners();
  for (std::size_t i = 0; i < corners.size(); ++i) {
    d.pixels.emplace_back(corners[i].x, corners[i].y);
    d.points.push_back(points[i]);
  }
  return d;
}

}  // namespace exoservo::calibration
