// exoservo compare: a grid of simulated sessions (exercises × controllers × subjects), a
// comparison table in markdown and JSON, and a combined report.
#include <fmt/core.h>

#include <filesystem>
#include <CLI/CLI.hpp>

#include <memory>
#include <sstream>
#include <vector>

#include "commands.hpp"
#include "exoservo/core/error.hpp"
#include "exoservo/report/comparison.hpp"
#include "exoservo/report/output_files.hpp"
#include "summary.hpp"

namespace exoservo::apps {
namespace {

struct CompareOptions {
  std::string exercises;
  std::string controllers;
  std::string subjects = "s1";
  std::string out_dir;
  std::string config;
  std::uint64_t seed = 1;
  std::string camera;
  std::string record_dir;  ///< "": none; else one dataset per run below it
  bool quiet = false;
};

std::vector<std::string> split_names(const std::string& option, const std::string& text) {
  std::vector<std::string> names;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item.empty()) {
      throw InputError(option + ": empty name in '" + text + "'");
    }
    names.push_back(item);
  }
  if (names.empty()) {
    throw InputError(option + ": at least one name is needed");
  }
  return names;
}

int run_compare(const CompareOptions& o) {
  const auto exercises = split_names("--exercises", o.exercises);
  const auto controllers = split_names("--controllers", o.controllers);
  const auto subjects = split_names("--subjects", o.subjects);
  if (!o.record_dir.empty()) {
    report::check_new_or_empty(o.record_dir, "--record");
    std::error_code ec;
    if (std::filesystem::weakly_canonical(o.record_dir, ec) == std::filesystem::weakly_canonical(o.out_dir, ec)) {
      throw InputError("--record " + o.record_dir + ": the same folder as --out (the datasets need their own)");
    }
  }
  report::prepare_output_dir(o.out_dir);
  std::vector<report::ComparedRun> runs;
  const std::size_t total = exercises.size() * controllers.size() * subjects.size();
  for (const std::string& exercise : exercises) {
    for (const std::string& subject : subjects) {
      for (const std::string& controller : controllers) {
        sim::SimulationRequest request;
        request.exercise = exercise;
        request.controller = controller;
        request.subject = subject;
        request.seed = o.seed;
        request.config = o.config;
        request.camera = o.camera;
        request.show_progress = !o.quiet;
        const auto stem = [](const std::string& s) {
          const std::string base = s.substr(s.find_last_of('/') + 1);
          return base.substr(0, base.rfind(".yaml") == std::string::npos ? base.size() : base.rfind(".yaml"));
        };
        const std::string run_name = stem(exercise) + "--" + stem(controller) + "--" + stem(subject);
        request.out_dir = o.out_dir + "/" + run_name;
        if (!o.record_dir.empty()) {
          request.record_dir = o.record_dir + "/" + run_name;
        }
        if (!o.quiet) {
          fmt::print(stderr, "run {}/{}\n", runs.size() + 1, total);
        }
        sim::SimulationOutcome run = sim::run_simulation(request);
        runs.push_back({exercise, controller, subject, run.out_dir, std::move(run.info), std::move(run.metrics),
                        std::move(run.t), std::move(run.moving_error_deg), std::move(run.cartesian_error_mm)});
      }
    }
  }
  const std::string markdown = report::comparison_markdown(runs);
  const std::string cartesian_md = report::table4_markdown(runs, exercises, controllers, subjects);
  report::write_file_atomically(o.out_dir + "/comparison.md", markdown + cartesian_md);
  report::write_file_atomically(o.out_dir + "/comparison.json", report::comparison_json(runs));
  report::write_file_atomically(o.out_dir + "/report.html", report::comparison_html(runs, exercises, subjects, markdown));
  fmt::print("{}{}\nwritten: {}/comparison.md, comparison.json, report.html\n", markdown, cartesian_md, o.out_dir);
  return kExitOk;
}

}  // namespace

Command add_compare_command(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("compare", "Run a grid of simulated sessions and compare them");
  auto o = std::make_shared<CompareOptions>();
  sub->add_option("--exercises", o->exercises, "Comma-separated exercise names or files")->required();
  sub->add_option("--controllers", o->controllers, "Comma-separated controller names or files")->required();
  sub->add_option("--subjects", o->subjects, "Comma-separated subject names or files")->capture_default_str();
  sub->add_option("--out", o->out_dir, "Output folder, new or empty")->required();
  add_seed_option(*sub, o->seed, "Seed for every run");
  sub->add_option("--config", o->config, "Session file (default: the shipped sim/default.yaml)");
  sub->add_option("--camera", o->camera, "Simulated camera: sim (rendered), ideal or off (default: the session file)");
  sub->add_option("--record", o->record_dir, "Record each run as a dataset below this folder (new or empty)");
  sub->add_flag("--quiet", o->quiet, "No progress output");
  return {sub, [o]() { return run_compare(*o); }};
}

}  // namespace exoservo::apps
