#include "exoservo/sim/board_views.hpp"

#include <cmath>
#include <random>

#include "exoservo/core/error.hpp"

namespace exoservo::sim {

namespace {

// Poses of a target whose outer edge is ±margin_x, ±margin_y in its frame, each rendered.
std::vector<BoardView> render_views(vision::SimulatedCamera& sim, const vision::CameraModel& camera, double margin_x,
                                    double margin_y, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<BoardView> views;
  for (int attempts = 0; static_cast<int>(views.size()) < count; ++attempts) {
    if (attempts > 1000 * std::max(1, count)) {
      throw InputError("rendered board views: the board does not fit in the image at 0.45–0.85 m");
    }
    const double z = 0.45 + 0.4 * uniform(rng);
    const core::Vector2 pixel(camera.width * (0.15 + 0.7 * uniform(rng)), camera.height * (0.15 + 0.7 * uniform(rng)));
    const double tilt = core::deg_to_rad(15.0 + 25.0 * uniform(rng));
    const double axis = 2.0 * core::kPi * uniform(rng);
    const double roll = core::deg_to_rad(60.0 * uniform(rng) - 30.0);
    core::Isometry3 T = core::Isometry3::Identity();
    T.translation() = camera.unproject(pixel) * z;
    T.linear() = (Eigen::AngleAxisd(tilt, core::Vector3(std::cos(axis), std::sin(axis), 0.0)) *
                  Eigen::AngleAxisd(roll, core::Vector3::UnitZ()))
                     .toRotationMatrix();
    bool inside = true;
    for (int k = 0; k < 4; ++k) {
      const core::Vector3 p = T * core::Vector3((k & 1) ? margin_x : -margin_x, (k & 2) ? margin_y : -margin_y, 0.0);
      const core::Vector2 px = camera.project(p);
      inside = inside && p.z() > 0.1 && px.x() > 2 && px.y() > 2 && px.x() < camera.width - 3 &&
               px.y() < camera.height - 3;
    }
    if (inside) {
      views.push_back({T, sim.render(T, 0.0)->image});
    }
  }
  return views;
}

vision::SimulatedCameraConfig for_calibration(vision::SimulatedCameraConfig config) {
  config.drop_probability = 0.0;  // a calibration keeps the views it takes
  config.occlusion_probability = 0.0;
  return config;
}

}  // namespace

std::vector<BoardView> render_board_views(const vision::CameraModel& camera, const vision::Chessboard& board,
                                          int count, std::uint64_t seed, vision::SimulatedCameraConfig config) {
  vision::SimulatedCamera sim(camera, board, for_calibration(config), seed);
  // The margin's outer edge: one square beyond the outer squares.
  return render_views(sim, camera, 0.5 * (board.cols + 3) * board.square, 0.5 * (board.rows + 3) * board.square, count,
                      seed);
}

std::vector<BoardView> render_grid_views(const vision::CameraModel& camera, const vision::TagGrid& grid, int count,
                                         std::uint64_t seed, vision::SimulatedCameraConfig config) {
  if (const std::string why = grid.problem(); !why.empty()) {
    throw InputError("tag grid: " + why);
  }
  vision::SimulatedCamera sim(camera, grid.bundle(), for_calibration(config), seed);
  return render_views(sim, camera, grid.half_width(), grid.half_height(), count, seed);
}

}  // namespace exoservo::sim
