// exoservo calibrate intrinsics: views of a target → the camera's intrinsics, written as OpenCV
// FileStorage and ROS camera_info, with a report (docs/calibration.md).
#pragma once

#include <cstdint>
#include <string>

namespace exoservo::calibrate {

struct IntrinsicsRequest {
  std::string input;    ///< a folder of images, a video, a camera, or a dataset (its cam0/)
  std::string pattern;  ///< chessboard:COLSxROWS:SQUARE_M
  std::string model = "pinhole-radtan";
  std::string out;      ///< the OpenCV FileStorage file (.yaml); companions beside it
  int every = 1;        ///< use every n-th frame
  int max_views = 60;   ///< stop after this many frames with the target found
  bool show_progress = true;
};

/// Runs it; returns the summary to print. Throws InputError on bad input, writing nothing.
std::string run_calibrate_intrinsics(const IntrinsicsRequest& request);

struct RenderBoardRequest {
  std::string pattern;
  std::string config;      ///< session file; "": sim/default.yaml
  std::string intrinsics;  ///< name or file in place of the session's intrinsics file
  int views = 20;
  std::uint64_t seed = 1;
  std::string out;  ///< a new or empty folder
};

/// Simulation: views of the board through the session's true camera (its intrinsics file with the
/// uncertainty's focal-length scale, as `sim` renders), as PNGs (view_000.png, …) and that camera
/// (true_intrinsics.yaml), to calibrate against. Returns the summary.
std::string run_render_board(const RenderBoardRequest& request);

struct TargetRequest {
  std::string family = "36h11";
  std::string grid = "6x4";  ///< COLSxROWS
  double tag_size = 0.04;    ///< m
  double spacing = 0.01;     ///< m
  int first_id = 0;
  std::string out;  ///< the SVG (.svg); the grid file NAME.yaml beside it
};

/// A printable SVG of a tag grid and its grid file (for --pattern apriltag-grid:FILE).
std::string run_calibrate_target(const TargetRequest& request);

/// The companion files of --out FILE: FILE without its extension, then the suffix.
std::string companion_path(const std::string& out, const std::string& suffix);

}  // namespace exoservo::calibrate
