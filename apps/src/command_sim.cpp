// exoservo sim: one simulated session; writes metrics.json, log.csv and report.html.
#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include <memory>

#include "commands.hpp"
#include "summary.hpp"

namespace exoservo::apps {

Command add_sim_command(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("sim", "Simulate a therapy session on the simulated exoskeleton and subject");
  auto request = std::make_shared<sim::SimulationRequest>();
  // The main job (issue 5): seed 001's reaching task under adaptive visual TDE control, camera in
  // the loop (the session file's camera: rendered).
  request->exercise = "reaching";
  request->subject = "s1";
  auto quiet = std::make_shared<bool>(false);
  sub->add_option("--exercise", request->exercise, "Exercise name (exoservo exercises) or file")->capture_default_str();
  sub->add_option("--controller", request->controller,
                  "Controller name (exoservo controllers) or file (default: adaptive-tde for a Cartesian exercise, "
                  "ctc for a joint one)");
  sub->add_option("--subject", request->subject, "Subject name (exoservo subjects) or file")->capture_default_str();
  add_seed_option(*sub, request->seed, "Seed of the plant's perturbations and noise");
  sub->add_option("--config", request->config, "Session file (default: the shipped sim/default.yaml)");
  sub->add_option("--robot", request->robot, "Robot name or file")->capture_default_str();
  sub->add_option("--camera", request->camera,
                  "Simulated camera: sim (rendered), ideal or off (default: the session file)");
  sub->add_option("--out", request->out_dir, "Output folder, new or empty (default: runs/<timestamp>)");
  sub->add_option("--record", request->record_dir,
                  "Record the session as a dataset into this folder, new or empty (datasets/README.md)");
  sub->add_option("--calibration", request->calibration,
                  "Calibration file (exoservo calibrate extrinsics): the camera placement the loop believes, and "
                  "the arm's corrections (default: the session's uncertainty draw)");
  sub->add_option("--intrinsics", request->intrinsics,
                  "Intrinsics the loop's tracker uses, name or file (default: the session's; the true camera is "
                  "the session's file with its camera_scale)");
  sub->add_flag("--quiet", *quiet, "No progress bar");
  return {sub, [request, quiet]() {
            sim::SimulationRequest r = *request;
            if (r.out_dir.empty()) {
              r.out_dir = fresh_run_dir("runs");
            }
            r.show_progress = !*quiet;
            fmt::print("{}", summary_table(sim::run_simulation(r)));
            return kExitOk;
          }};
}

}  // namespace exoservo::apps
