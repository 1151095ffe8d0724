// Sub-pixel refinement of a detected tag's four outer corners from its edges.
//
// apriltag fits its quad to the whole contour, corners included. Blur rounds the corners of the
// black square, so that fit shrinks it (a +2 mm depth bias at 1 m with 0.7 px of blur, measured
// on rendered frames), and at the far end of the range (a 6 cm tag is 21 px wide at 1.5 m) its
// 0.2 px p95 corner scatter is 14 mm of depth. Here each edge is re-measured away from the
// corners: along the edge's middle 70 %, the intensity profile across it gives the sub-pixel
// point where it crosses halfway between the black border and the white ring; the points are
// undistorted, a straight line is fitted through them (edges are straight only without the lens
// distortion), and adjacent lines intersect in the refined corners.
#pragma once

#include <array>
#include <opencv2/core.hpp>

#include "exoservo/vision/camera_model.hpp"

namespace exoservo::vision {

struct RefinedCorners {
  bool ok = false;
  std::array<Vector2, 4> undistorted;  ///< ideal-pinhole pixels
  std::array<Vector2, 4> distorted;    ///< the same corners in the image
};

/// `corners`: apriltag order, distorted pixels (pixel centres at integers). `cells_across`: the
/// number of cells across the black border square (the family's width_at_border), which bounds
/// how far across an edge the profile may look. Falls back (ok = false) when an edge is too short
/// or too blurred to measure, or a corner would move by more than 1.5 px.
RefinedCorners refine_corners(const cv::Mat& gray, const std::array<Vector2, 4>& corners, int cells_across,
                              const CameraModel& camera);

}  // namespace exoservo::vision
