// Rendered views of a chessboard or a tag grid, as an intrinsics calibration would take them (issue 12): poses
// spread over the image, 0.45–0.85 m away, tilted 15–40° about a random in-plane axis, the whole
// board and its margin in view. Deterministic per seed.
#pragma once

#include <cstdint>
#include <vector>

#include "exoservo/vision/simulated_camera.hpp"
#include "exoservo/vision/tag_grid.hpp"

namespace exoservo::sim {

struct BoardView {
  core::Isometry3 T_cam_board;
  vision::Image image;
};

std::vector<BoardView> render_board_views(const vision::CameraModel& camera, const vision::Chessboard& board,
                                          int count, std::uint64_t seed, vision::SimulatedCameraConfig config = {});
/// The same for a printed tag grid (its frame's pose in T_cam_board).
std::vector<BoardView> render_grid_views(const vision::CameraModel& camera, const vision::TagGrid& grid, int count,
                                         std::uint64_t seed, vision::SimulatedCameraConfig config = {});

}  // namespace exoservo::sim
