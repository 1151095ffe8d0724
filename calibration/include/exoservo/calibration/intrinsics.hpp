// Camera intrinsics from views of a planar target (issue 12, docs/calibration.md): detected points,
// a Ceres solve of the pinhole + radial–tangential model over every view, outlier views rejected
// one by one, each parameter's standard deviation, and what the views covered.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "exoservo/core/types.hpp"
#include "exoservo/vision/camera_model.hpp"
#include "exoservo/vision/chessboard.hpp"
#include "exoservo/vision/image.hpp"
#include "exoservo/vision/tag_grid.hpp"

namespace exoservo::calibration {

/// Which distortion coefficients are solved: k1 k2 p1 p2 (k3 held at 0), all five, or a fisheye
/// lens's k1 k2 k3 k4 (OpenCV's equidistant model, cv::fisheye).
enum class DistortionModel { kPinholeRadtan, kPinholeRadtanK3, kFisheye };

/// "pinhole-radtan", "pinhole-radtan-k3" or "fisheye"; anything else is an InputError naming the
/// choices.
DistortionModel parse_distortion_model(const std::string& name);
const char* to_string(DistortionModel model) noexcept;

/// One view's detections: pixels and the matching points in the target's frame (z = 0).
struct ViewDetections {
  std::string name;
  std::vector<core::Vector2> pixels;
  std::vector<core::Vector3> points;
};

/// The board's inner corners in a gray or colour image, refined to subpixel
/// (cv::findChessboardCorners, cv::cornerSubPix); pixels empty when the board is not found whole.
ViewDetections detect_chessboard(const vision::Image& image, const vision::Chessboard& board, const std::string& name);

/// Every grid tag found in the image, its four corners as the detector refines them (apriltag
/// through the tag tracker); pixels empty when none is found.
ViewDetections detect_tag_grid(const vision::Image& image, const vision::TagGrid& grid, const std::string& name);

struct IntrinsicsOptions {
  DistortionModel model = DistortionModel::kPinholeRadtan;
  int min_views = 5;             ///< fewer usable views than this is an error
  double outlier_factor = 3.0;   ///< a view is rejected if its RMS exceeds this × the median …
  double outlier_floor_px = 0.5; ///< … and this (views at the noise floor are never rejected)
};

struct ViewFit {
  std::string name;
  bool used = true;
  std::string rejected;  ///< why not used ("" when used)
  double rms_px = 0.0;
  double tilt_deg = 0.0;  ///< between the target's normal and the optical axis
  core::Isometry3 T_cam_target = core::Isometry3::Identity();
  std::vector<core::Vector2> pixels;     ///< detected
  std::vector<core::Vector2> residuals;  ///< detected − projected, px
};

/// Parameter order of `sigma`: fx fy cx cy k1 k2 p1 p2 k3 k4 (p1, p2 held for a fisheye lens, k4
/// for the others).
inline constexpr std::array<const char*, 10> kIntrinsicNames = {"fx", "fy", "cx", "cy", "k1",
                                                                "k2", "p1", "p2", "k3", "k4"};

/// A camera's lens parameters in kIntrinsicNames' order.
std::array<double, 10> lens_parameters(const vision::CameraModel& camera) noexcept;

struct IntrinsicsResult {
  vision::CameraModel camera;
  DistortionModel model = DistortionModel::kPinholeRadtan;
  std::array<double, 10> sigma{};  ///< one standard deviation; 0 for a held parameter
  double rms_px = 0.0;            ///< over the used views' points
  std::vector<ViewFit> views;     ///< every view given, in order
  int used_views = 0;
  int points = 0;  ///< used
  /// Which cells of a coverage_cols × coverage_rows grid over the image saw a used point, and how
  /// many: the image's corners and edges are where distortion is learnt.
  int coverage_cols = 8;
  int coverage_rows = 6;
  std::vector<int> coverage;  ///< row by row
  double coverage_fraction = 0.0;
  double tilt_min_deg = 0.0;
  double tilt_max_deg = 0.0;
  int solver_iterations = 0;
  std::vector<std::string> warnings;  ///< figures outside docs/calibration.md's acceptable ranges
};

/// Solves the intrinsics from views (those without detections are listed, unused). Throws
/// InputError when fewer than options.min_views views have detections (naming how many and which
/// were empty) or when the views cannot determine the focal length (all seen face-on, or the
/// target parallel in all of them).
IntrinsicsResult calibrate_intrinsics(const std::vector<ViewDetections>& views, int width, int height,
                                      const IntrinsicsOptions& options);

}  // namespace exoservo::calibration
