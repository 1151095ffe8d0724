// exoservo calibrate: camera intrinsics from views of a target, the camera-to-robot extrinsics and
// the arm's kinematics from a recorded calibration dataset (docs/calibration.md).
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <vector>

#include "exoservo/calibrate/calibrate_extrinsics.hpp"
#include "exoservo/calibrate/calibrate_intrinsics.hpp"
#include "exoservo/calibrate/calibrate_plan.hpp"
#include "commands.hpp"

namespace exoservo::apps {

namespace {

// Each registers one subcommand of `calibrate` and returns its work, which runs when it was chosen.
using Action = std::function<void()>;

Action add_intrinsics(CLI::App& sub) {
  CLI::App* intrinsics = sub.add_subcommand(
      "intrinsics", "Camera intrinsics from views of a chessboard or a tag grid: OpenCV FileStorage and ROS "
                    "camera_info, a report");
  auto r = std::make_shared<calibrate::IntrinsicsRequest>();
  intrinsics->add_option("INPUT", r->input, "A folder of images, a video, a camera (v4l2:/dev/video0), or a dataset")
      ->required();
  intrinsics->add_option("--pattern", r->pattern,
                         "chessboard:COLSxROWS:SQUARE_M (inner corners; the square in metres) or apriltag-grid:FILE")
      ->required();
  intrinsics->add_option("--model", r->model, "pinhole-radtan (k1 k2 p1 p2), pinhole-radtan-k3 or fisheye (k1 k2 k3 k4, OpenCV's equidistant)")
      ->capture_default_str();
  intrinsics->add_option("--out", r->out, "The intrinsics file to write (.yaml, OpenCV FileStorage); beside it "
                                          "NAME.camera_info.yaml, NAME.report.html and NAME.json")
      ->required();
  intrinsics->add_option("--every", r->every, "Use every n-th frame (a video's neighbours are nearly the same view)")
      ->capture_default_str();
  intrinsics->add_option("--max-views", r->max_views, "Stop after this many frames with the board found")
      ->capture_default_str();

  auto quiet = std::make_shared<bool>(false);
  intrinsics->add_flag("--quiet", *quiet, "No progress");
  return [intrinsics, r, quiet] {
    if (intrinsics->parsed()) {
      calibrate::IntrinsicsRequest request = *r;
      request.show_progress = !*quiet;
      fmt::print("{}", calibrate::run_calibrate_intrinsics(request));
    }
  };
}

Action add_render_board(CLI::App& sub) {
  CLI::App* render = sub.add_subcommand(
      "render-board", "Simulation: render views of a chessboard through a session's true camera, to calibrate it from");
  auto b = std::make_shared<calibrate::RenderBoardRequest>();
  render->add_option("--pattern", b->pattern, "chessboard:COLSxROWS:SQUARE_M or apriltag-grid:FILE")->required();
  render->add_option("--config", b->config, "Session file whose true camera renders (default: sim/default.yaml)");
  render->add_option("--intrinsics", b->intrinsics, "Intrinsics name or file in place of the session's");
  render->add_option("--views", b->views, "How many views")->capture_default_str();
  add_seed_option(*render, b->seed, "Seed of the poses and the pixel noise");
  render->add_option("--out", b->out, "Output folder, new or empty")->required();
  return [render, b] {
    if (render->parsed()) fmt::print("{}", calibrate::run_render_board(*b));
  };
}

Action add_extrinsics(CLI::App& sub) {
  auto quiet = std::make_shared<bool>(false);
  CLI::App* extrinsics = sub.add_subcommand(
      "extrinsics", "Camera placement (T_cam_base), the cuff's mounting and, with --kinematics, the arm's corrections "
                    "from a recorded calibration dataset (exoservo calibrate plan, then sim/run --record)");
  auto e = std::make_shared<calibrate::ExtrinsicsRequest>();
  extrinsics->add_option("DATASET", e->dataset, "The recorded calibration dataset")->required();
  extrinsics->add_flag("--kinematics", e->kinematics,
                       "Also solve the upper-arm and forearm lengths and the joint offsets the dwells determine");
  extrinsics->add_option("--intrinsics", e->intrinsics,
                         "Camera intrinsics, name or file (default: the dataset's copy); use the calibrated ones");
  extrinsics->add_option("--out", e->out, "The calibration file to write (.yaml); NAME.json beside it")->required();
  extrinsics->add_flag("--quiet", *quiet, "No progress");

  return [extrinsics, e, quiet] {
    if (extrinsics->parsed()) {
      calibrate::ExtrinsicsRequest request = *e;
      request.show_progress = !*quiet;
      fmt::print("{}", calibrate::run_calibrate_extrinsics(request));
    }
  };
}

Action add_target(CLI::App& sub) {
  CLI::App* target = sub.add_subcommand("target", "A printable SVG of an AprilTag grid, and its grid file");
  auto t = std::make_shared<calibrate::TargetRequest>();
  target->add_option("--family", t->family, "Tag family")->capture_default_str();
  target->add_option("--grid", t->grid, "COLSxROWS tags")->capture_default_str();
  target->add_option("--tag-size", t->tag_size, "Each tag's black square, m")->capture_default_str();
  target->add_option("--spacing", t->spacing, "White between two tags' black squares, m")->capture_default_str();
  target->add_option("--first-id", t->first_id, "The first tag's id (the others follow row by row)")
      ->capture_default_str();
  target->add_option("--out", t->out, "The SVG to write (.svg); NAME.yaml beside it")->required();

  return [target, t] {
    if (target->parsed()) fmt::print("{}", calibrate::run_calibrate_target(*t));
  };
}

Action add_plan(CLI::App& sub) {
  CLI::App* plan = sub.add_subcommand(
      "plan", "A joint-space exercise whose dwells make the extrinsics and the kinematics observable, each pose "
              "showing the cuff's tags to the camera (greedy on the information's log-determinant)");
  auto p = std::make_shared<calibrate::PlanRequest>();
  plan->add_option("--poses", p->poses, "How many dwell poses")->capture_default_str();
  plan->add_option("--config", p->config,
                   "Session file: the camera's placement, intrinsics and bundle, and the nominal arm the torque check "
                   "weighs (default: the shipped sim/default.yaml)");
  plan->add_option("--robot", p->robot, "Robot name or file")->capture_default_str();
  plan->add_option("--rest-deg", p->rest_deg, "The posture it starts and ends in, 7 angles in degrees")
      ->capture_default_str();
  plan->add_option("--dwell-s", p->dwell_s, "Still time at each pose")->capture_default_str();
  plan->add_option("--max-velocity-deg-s", p->max_velocity_deg_s, "Peak joint speed between poses")
      ->capture_default_str();
  plan->add_option("--torque-fraction", p->torque_fraction,
                   "Only poses where the arm's weight asks each joint for at most this fraction of its rating "
                   "(the rest is for the moves, the feedback and a heavier subject)")
      ->capture_default_str();
  add_seed_option(*plan, p->seed, "Seed of the candidate postures");
  plan->add_option("--out", p->out, "The exercise file to write (.yaml)")->required();

  return [plan, p] {
    if (plan->parsed()) fmt::print("{}", calibrate::run_calibrate_plan(*p));
  };
}

}  // namespace

Command add_calibrate_command(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("calibrate", "Calibrate the camera (docs/calibration.md)");
  sub->require_subcommand(1);
  const std::vector<Action> actions{add_intrinsics(*sub), add_render_board(*sub), add_extrinsics(*sub),
                                    add_target(*sub), add_plan(*sub)};
  return {sub, [actions]() {
            for (const Action& action : actions) action();
            return kExitOk;
          }};
}

}  // namespace exoservo::apps
