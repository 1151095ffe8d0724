// exoservo calibrate: camera intrinsics from views of a target (docs/calibration.md).
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <memory>

#include "calibrate_intrinsics.hpp"
#include "commands.hpp"

namespace exoservo::apps {

Command add_calibrate_command(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("calibrate", "Calibrate the camera (docs/calibration.md)");
  sub->require_subcommand(1);
  CLI::App* intrinsics = sub->add_subcommand(
      "intrinsics", "Camera intrinsics from views of a chessboard: OpenCV FileStorage and ROS camera_info, a report");
  auto r = std::make_shared<IntrinsicsRequest>();
  auto quiet = std::make_shared<bool>(false);
  intrinsics->add_option("INPUT", r->input, "A folder of images, a video, a camera (v4l2:/dev/video0), or a dataset")
      ->required();
  intrinsics->add_option("--pattern", r->pattern, "chessboard:COLSxROWS:SQUARE_M (inner corners; the square in metres)")
      ->required();
  intrinsics->add_option("--model", r->model, "pinhole-radtan (k1 k2 p1 p2) or pinhole-radtan-k3")
      ->capture_default_str();
  intrinsics->add_option("--out", r->out, "The intrinsics file to write (.yaml, OpenCV FileStorage); beside it "
                                          "NAME.camera_info.yaml, NAME.report.html and NAME.json")
      ->required();
  intrinsics->add_option("--every", r->every, "Use every n-th frame (a video's neighbours are nearly the same view)")
      ->capture_default_str();
  intrinsics->add_option("--max-views", r->max_views, "Stop after this many frames with the board found")
      ->capture_default_str();
  intrinsics->add_flag("--quiet", *quiet, "No progress");

  CLI::App* render = sub->add_subcommand(
      "render-board", "Simulation: render views of a chessboard through a camera, to calibrate it from");
  auto b = std::make_shared<RenderBoardRequest>();
  render->add_option("--pattern", b->pattern, "chessboard:COLSxROWS:SQUARE_M")->required();
  render->add_option("--intrinsics", b->intrinsics, "The true camera: name (config/cameras/) or file")
      ->capture_default_str();
  render->add_option("--views", b->views, "How many views")->capture_default_str();
  add_seed_option(*render, b->seed, "Seed of the poses and the pixel noise");
  render->add_option("--out", b->out, "Output folder, new or empty")->required();
  return {sub, [r, quiet, intrinsics, b, render]() {
            if (render->parsed()) {
              fmt::print("{}", run_render_board(*b));
            }
            if (intrinsics->parsed()) {
              IntrinsicsRequest request = *r;
              request.show_progress = !*quiet;
              fmt::print("{}", run_calibrate_intrinsics(request));
            }
            return kExitOk;
          }};
}

}  // namespace exoservo::apps
