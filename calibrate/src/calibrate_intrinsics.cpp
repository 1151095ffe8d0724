#include "exoservo/calibrate/calibrate_intrinsics.hpp"

#include <fmt/core.h>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "calibrate_report.hpp"
#include "exoservo/calibration/intrinsics.hpp"
#include "exoservo/core/error.hpp"
#include "exoservo/vision/camera_file.hpp"
#include "exoservo/vision/frame_source.hpp"
#include "exoservo/report/output_files.hpp"
#include "exoservo/sim/board_views.hpp"
#include "exoservo/session/config_paths.hpp"
#include "exoservo/session/session_file.hpp"
#include "exoservo/sim/simulation_config.hpp"

namespace exoservo::calibrate {
namespace {

namespace fs = std::filesystem;

// --pattern: a chessboard, or a tag grid's file.
struct Pattern {
  std::optional<vision::Chessboard> board;
  std::optional<vision::TagGrid> grid;

  calibration::ViewDetections detect(const vision::Image& image, const std::string& name) const {
    return board ? calibration::detect_chessboard(image, *board, name) : calibration::detect_tag_grid(image, *grid, name);
  }
};

// "chessboard:9x6:0.025" or "apriltag-grid:FILE"
Pattern parse_pattern(const std::string& spec) {
  const std::string usage = "--pattern: expected chessboard:COLSxROWS:SQUARE_M (inner corners, as OpenCV counts them, "
                            "and the square's side in metres, e.g. chessboard:9x6:0.025) or apriltag-grid:FILE (the "
                            "grid file exoservo calibrate target writes); got '" + spec + "'";
  Pattern pattern;
  const std::string grid_prefix = "apriltag-grid:";
  if (spec.rfind(grid_prefix, 0) == 0) {
    pattern.grid = vision::load_tag_grid(spec.substr(grid_prefix.size()));
    return pattern;
  }
  const std::string prefix = "chessboard:";
  if (spec.rfind(prefix, 0) != 0) {
    throw InputError(usage);
  }
  const std::string rest = spec.substr(prefix.size());
  const std::size_t x = rest.find('x');
  const std::size_t colon = rest.find(':');
  if (x == std::string::npos || colon == std::string::npos || colon < x) {
    throw InputError(usage);
  }
  vision::Chessboard board;
  try {
    std::size_t used = 0;
    const std::string cols = rest.substr(0, x);
    const std::string rows = rest.substr(x + 1, colon - x - 1);
    const std::string square = rest.substr(colon + 1);
    board.cols = std::stoi(cols, &used);
    if (used != cols.size()) throw std::invalid_argument(cols);
    board.rows = std::stoi(rows, &used);
    if (used != rows.size()) throw std::invalid_argument(rows);
    board.square = std::stod(square, &used);
    if (used != square.size()) throw std::invalid_argument(square);
  } catch (const std::logic_error&) {
    throw InputError(usage);
  }
  if (const std::string why = board.problem(); !why.empty()) {
    throw InputError("--pattern " + spec + ": " + why);
  }
  pattern.board = board;
  return pattern;
}

std::string frame_source_spec(const std::string& input) {
  // A dataset: its camera stream's images, in their recorded order.
  if (fs::exists(fs::path(input) / "meta.yaml")) {
    const fs::path images = fs::path(input) / "cam0" / "data";
    if (!fs::is_directory(images)) {
      throw InputError(input + ": a dataset without images (cam0/data/): it was recorded with the ideal camera");
    }
    return images.string();
  }
  return input;
}

nlohmann::ordered_json metrics_json(const calibration::IntrinsicsResult& r, const IntrinsicsRequest& request,
                                    int frames) {
  nlohmann::ordered_json j;
  j["schema"] = "exoservo.intrinsics/1";
  j["input"] = request.input;
  j["pattern"] = request.pattern;
  j["model"] = calibration::to_string(r.model);
  j["frames_read"] = frames;
  j["views_used"] = r.used_views;
  j["points_used"] = r.points;
  j["rms_px"] = r.rms_px;
  const std::array<double, 10> p = calibration::lens_parameters(r.camera);
  nlohmann::ordered_json params;
  for (std::size_t i = 0; i < p.size(); ++i) {
    params[calibration::kIntrinsicNames[i]] = {{"value", p[i]}, {"sigma", r.sigma[i]}};
  }
  j["parameters"] = params;
  j["coverage"] = {{"cols", r.coverage_cols}, {"rows", r.coverage_rows}, {"fraction", r.coverage_fraction},
                   {"points", r.coverage}};
  j["tilt_deg"] = {{"min", r.tilt_min_deg}, {"max", r.tilt_max_deg}};
  nlohmann::ordered_json views = nlohmann::ordered_json::array();
  for (const calibration::ViewFit& v : r.views) {
    nlohmann::ordered_json view = {{"name", v.name}, {"used", v.used}};
    if (v.used) {
      view["rms_px"] = v.rms_px;
      view["tilt_deg"] = v.tilt_deg;
    } else {
      view["rejected"] = v.rejected;
    }
    views.push_back(view);
  }
  j["views"] = views;
  j["solver_iterations"] = r.solver_iterations;
  j["warnings"] = r.warnings;
  return j;
}

}  // namespace

std::string run_render_board(const RenderBoardRequest& request) {
  const Pattern pattern = parse_pattern(request.pattern);
  if (request.views < 1 || request.views > 1000) {
    throw InputError("--views: expected 1 to 1000, got " + std::to_string(request.views));
  }
  const std::string session_path =
      request.config.empty() ? session::resolve_config_file("sim", "default") : request.config;
  const session::SessionFile config = session::load_session_file(session_path);
  const double camera_scale = sim::load_simulation_config(session_path).uncertainty.camera_scale;
  vision::CameraModel camera =
      request.intrinsics.empty() ? config.camera.intrinsics
                                 : vision::load_camera(session::resolve_config_file("cameras", request.intrinsics));
  camera.fx *= 1.0 + camera_scale;  // the true camera, as sim::run_session makes it
  camera.fy *= 1.0 + camera_scale;
  report::check_new_or_empty(request.out, "--out");
  const std::vector<sim::BoardView> views =
      pattern.board ? sim::render_board_views(camera, *pattern.board, request.views, request.seed)
                    : sim::render_grid_views(camera, *pattern.grid, request.views, request.seed);
  report::prepare_output_dir(request.out);
  for (std::size_t i = 0; i < views.size(); ++i) {
    vision::save_image(fmt::format("{}/view_{:03d}.png", request.out, i), views[i].image);
  }
  report::write_file_atomically(request.out + "/true_intrinsics.yaml",
                                vision::camera_file_text(camera, vision::CameraFileFormat::kOpenCv));
  return fmt::format("{} views of {} through the true {} (focal length × {}) → {}\n", views.size(), request.pattern,
                     camera.name, 1.0 + camera_scale, request.out);
}

std::string run_calibrate_target(const TargetRequest& request) {
  vision::TagGrid grid;
  grid.family = request.family;
  const std::size_t x = request.grid.find('x');
  try {
    std::size_t used = 0;
    grid.cols = std::stoi(request.grid.substr(0, x), &used);
    if (x == std::string::npos || used != x) throw std::invalid_argument(request.grid);
    grid.rows = std::stoi(request.grid.substr(x + 1), &used);
    if (used != request.grid.size() - x - 1) throw std::invalid_argument(request.grid);
  } catch (const std::logic_error&) {
    throw InputError("--grid: expected COLSxROWS, e.g. 6x4; got '" + request.grid + "'");
  }
  grid.tag_size = request.tag_size;
  grid.spacing = request.spacing;
  grid.first_id = request.first_id;
  if (const std::string why = grid.problem(); !why.empty()) {
    throw InputError("calibrate target: " + why);
  }
  if (fs::path(request.out).extension() != ".svg") {
    throw InputError("--out " + request.out + ": expected a .svg file (the grid file is written beside it)");
  }
  const std::string grid_path = companion_path(request.out, ".yaml");
  for (const std::string& path : {request.out, grid_path}) {
    if (fs::exists(path)) {
      throw InputError("--out: " + path + " exists; remove it or choose another name (nothing was overwritten)");
    }
  }
  report::write_files_together({{grid_path, vision::tag_grid_yaml(grid)}, {request.out, vision::tag_grid_svg(grid)}});
  return fmt::format(
      "tag grid {}×{} of {} from id {}, {:.1f} mm tags {:.1f} mm apart ({:.0f} × {:.0f} mm) → {}, grid file {}\n"
      "  print at 100 % and measure a tag's black square: it must be {:.1f} mm (else change tag_size_m in the grid "
      "file to what you measure); mount it flat; then calibrate intrinsics … --pattern apriltag-grid:{}\n",
      grid.cols, grid.rows, grid.family, grid.first_id, grid.tag_size * 1000, grid.spacing * 1000,
      grid.half_width() * 2000, grid.half_height() * 2000, request.out, grid_path, grid.tag_size * 1000, grid_path);
}

std::string companion_path(const std::string& out, const std::string& suffix) {
  fs::path p(out);
  p.replace_extension();
  return p.string() + suffix;
}

std::string run_calibrate_intrinsics(const IntrinsicsRequest& request) {
  const Pattern pattern = parse_pattern(request.pattern);
  const calibration::DistortionModel model = calibration::parse_distortion_model(request.model);
  const std::string extension = fs::path(request.out).extension().string();
  if (extension != ".yaml" && extension != ".yml") {
    throw InputError("--out " + request.out + ": expected a .yaml file (OpenCV FileStorage); the ROS camera_info, "
                     "report and figures are written beside it");
  }
  const std::vector<std::string> outputs = {request.out, companion_path(request.out, ".camera_info.yaml"),
                                            companion_path(request.out, ".report.html"),
                                            companion_path(request.out, ".json")};
  for (const std::string& path : outputs) {
    if (fs::exists(path)) {
      throw InputError("--out: " + path + " exists; remove it or choose another name (nothing was overwritten)");
    }
  }
  if (request.every < 1 || request.max_views < 3) {
    throw InputError("--every must be at least 1 and --max-views at least 3");
  }

  const std::unique_ptr<vision::FrameSource> source = vision::open_frame_source(frame_source_spec(request.input));
  std::vector<calibration::ViewDetections> views;
  int width = 0;
  int height = 0;
  int frames = 0;
  int found = 0;
  const bool terminal = request.show_progress && ::isatty(::fileno(stderr)) == 1;
  while (found < request.max_views) {
    const std::optional<vision::Frame> frame = source->next();
    if (!frame) {
      break;
    }
    if (frames++ % request.every != 0) {
      continue;
    }
    const std::string name = fmt::format("frame {}", frame->sequence);
    if (width == 0) {
      width = frame->image.width;
      height = frame->image.height;
    } else if (frame->image.width != width || frame->image.height != height) {
      throw InputError(request.input + ": " + name + " is " + std::to_string(frame->image.width) + "×" +
                       std::to_string(frame->image.height) + ", the first frame " + std::to_string(width) + "×" +
                       std::to_string(height) + ": one camera, one size");
    }
    views.push_back(pattern.detect(frame->image, name));
    found += views.back().pixels.empty() ? 0 : 1;
    if (terminal) {  // redrawn in place; a log gets the one line below
      fmt::print(stderr, "\rcalibrate intrinsics: {} frames read, the board found in {}", frames, found);
    }
  }
  if (request.show_progress) {
    fmt::print(stderr, "{}calibrate intrinsics: {} frames read, the board found in {}\n", terminal ? "\r" : "", frames,
               found);
  }
  if (frames == 0) {
    throw InputError(request.input + ": no frames");
  }
  calibration::IntrinsicsOptions options;
  options.model = model;
  calibration::IntrinsicsResult result = calibration::calibrate_intrinsics(views, width, height, options);
  result.camera.name = fs::path(request.out).stem().string();

  const nlohmann::ordered_json metrics = metrics_json(result, request, frames);
  report::write_files_together(
      {{outputs[0], vision::camera_file_text(result.camera, vision::CameraFileFormat::kOpenCv)},
       {outputs[1], vision::camera_file_text(result.camera, vision::CameraFileFormat::kRos)},
       {outputs[2], intrinsics_report_html(result, request.input, request.pattern)},
       {outputs[3], metrics.dump(2) + "\n"}});

  std::string text = fmt::format("intrinsics of {} ({} views used of {} frames, {} points) → {}\n", request.input,
                                 result.used_views, frames, result.points, request.out);
  text += fmt::format("  reprojection RMS {:.3f} px; corners covered {:.0f} % of the image ({}×{} grid); tilts {:.0f}–{:.0f}°\n",
                      result.rms_px, 100.0 * result.coverage_fraction, result.coverage_cols, result.coverage_rows,
                      result.tilt_min_deg, result.tilt_max_deg);
  const std::array<double, 10> p = calibration::lens_parameters(result.camera);
  text += " ";
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (i >= 4 && result.sigma[i] == 0.0) {
      continue;  // a coefficient this model does not have
    }
    text += fmt::format(" {} {:.6g} ± {:.2g}", calibration::kIntrinsicNames[i], p[i], result.sigma[i]);
    if (i == 3) {
      text += "\n ";
    }
  }
  text += "\n";
  for (const calibration::ViewFit& v : result.views) {
    if (!v.used && v.rejected != "target not found") {
      text += "  not used: " + v.name + ": " + v.rejected + "\n";
    }
  }
  for (const std::string& w : result.warnings) {
    text += "  warning: " + w + "\n";
  }
  text += "  also written: " + outputs[1] + ", " + outputs[2] + ", " + outputs[3] + "\n";
  return text;
}

}  // namespace exoservo::calibrate
