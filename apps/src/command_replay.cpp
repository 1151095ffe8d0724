// exoservo replay: a recorded dataset run back through the tracker, the estimators and the law.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <memory>

#include "commands.hpp"
#include "exoservo/replay/replay_session.hpp"
#include "summary.hpp"

namespace exoservo::apps {

Command add_replay_command(CLI::App& app) {
  CLI::App* sub = app.add_subcommand(
      "replay",
      "Run a recorded dataset back through the tracker, the estimators and the law (open loop); a camera-only "
      "dataset (dataset import) through the tracker alone");
  auto r = std::make_shared<replay::ReplayRequest>();
  auto quiet = std::make_shared<bool>(false);
  sub->add_option("DATASET", r->dataset, "The dataset folder (exoservo sim --record)")->required();
  sub->add_option("--out", r->out_dir, "Output folder, new or empty")->required();
  sub->add_option("--tracker", r->tracker, "Detector settings, name (config/vision/) or file (default: the dataset's copy)");
  sub->add_option("--intrinsics", r->intrinsics, "Camera intrinsics, name (config/cameras/) or file (default: the dataset's copy)");
  sub->add_option("--bundle", r->bundle, "Tag bundle name or file (default: the dataset's copy)");
  sub->add_option("--controller", r->controller, "Controller name or file (default: the dataset's copy)");
  sub->add_option("--calibration", r->calibration, "Calibration file (exoservo calibrate extrinsics, or T_base_cam: [16] alone): the camera placement and the arm's corrections (default: the dataset's copy)");
  sub->add_flag("--recorded-measurements", r->recorded_measurements,
                "Replay the recorded measurements instead of tracking the images again (estimators and law only)");
  sub->add_flag("--quiet", *quiet, "No progress bar");
  return {sub, [r, quiet]() {
            replay::ReplayRequest request = *r;
            request.show_progress = !*quiet;
            fmt::print("{}", replay_summary(request, replay::run_replay(request)));
            return kExitOk;
          }};
}

}  // namespace exoservo::apps
