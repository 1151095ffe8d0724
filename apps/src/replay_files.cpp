#include "replay_files.hpp"

#include <stdlib.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>

#include <nlohmann/json.hpp>

#include "exoservo/session/config_paths.hpp"
#include "exoservo/core/config_node.hpp"
#include "exoservo/core/error.hpp"
#include "exoservo/datasets/reader.hpp"
#include "exoservo/report/html_report.hpp"
#include "exoservo/vision/camera_file.hpp"
#include "exoservo/vision/tag_bundle.hpp"
#include "exoservo/vision/tag_tracker.hpp"
#include "replay_session.hpp"

namespace exoservo::apps {

namespace fs = std::filesystem;

namespace {

// A new private folder under the temporary directory (mkdtemp: a name nobody else holds).
fs::path make_temp_dir() {
  std::string pattern = (fs::temp_directory_path() / "exoservo-replay-XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr) {
    throw Error("cannot create a temporary folder under " + fs::temp_directory_path().string() + " for the replay");
  }
  return pattern;
}

}  // namespace

ExtractedFiles::ExtractedFiles(const std::string& dataset, const datasets::DatasetMeta& meta)
    : dataset_(dataset), dir_(make_temp_dir()) {
  for (const auto& [role, text] : meta.files) {
    std::ofstream out(dir_ / (role + ".yaml"));
    out << text;
    if (!out.flush()) {
      fs::remove_all(dir_);
      throw Error((dir_ / (role + ".yaml")).string() + ": cannot be written (the temporary folder is full?)");
    }
    roles_.push_back(role);
  }
}

ExtractedFiles::~ExtractedFiles() {
  std::error_code ec;
  fs::remove_all(dir_, ec);
}

bool ExtractedFiles::has(const std::string& role) const {
  return std::find(roles_.begin(), roles_.end(), role) != roles_.end();
}

std::string ExtractedFiles::self_contained_session() const {
  YAML::Node session = YAML::LoadFile(path("session"));
  YAML::Node camera = session["camera"];
  if (camera && camera.IsMap()) {
    for (const auto& [key, role] : {std::pair<const char*, const char*>{"intrinsics", "intrinsics"},
                                    {"bundle", "bundle"},
                                    {"detector", "tracker"},
                                    {"simulated", "simulated_camera"}}) {
      if (has(role) && camera[key]) {
        camera[key] = path(role);
      }
    }
  }
  const std::string out = (dir_ / "session-self-contained.yaml").string();
  YAML::Emitter emitter;
  emitter << session;
  std::ofstream(out) << emitter.c_str() << "\n";
  return out;
}

std::string ExtractedFiles::path(const std::string& role) const {
  if (!has(role)) {
    const std::string option =
        role == "robot" || role == "session" || role == "exercise" ? "a dataset needs it" : "give one with --" + role;
    throw DatasetError(dataset_ + "/meta.yaml: no copy of the " + role + " file (" + option + ")");
  }
  return (dir_ / (role + ".yaml")).string();
}

std::unique_ptr<vision::TagTracker> make_tracker(const ReplayRequest& request, const ExtractedFiles& files,
                                                 const vision::CameraModel& lens) {
  const auto chosen = [&](const std::string& option, const char* category, const char* role) {
    return option.empty() ? files.path(role) : session::resolve_config_file(category, option);
  };
  return std::make_unique<vision::TagTracker>(lens, vision::load_bundle(chosen(request.bundle, "bundles", "bundle")),
                                              vision::load_detector_config(chosen(request.tracker, "vision", "tracker")));
}

std::uint64_t check_images_present(const std::string& dataset) {
  datasets::StreamReader<datasets::CameraRow> r(dataset, datasets::kCamera);
  datasets::CameraRow row;
  std::uint64_t n = 0;
  while (r.next(row)) {
    if (!fs::exists(dataset + "/" + datasets::kCamera + "/data/" + row.filename)) {
      throw DatasetError(dataset + "/cam0/data.csv line " + std::to_string(r.line()) + ": " + row.filename +
                         " is missing");
    }
    ++n;
  }
  return n;
}

std::string replay_html_head(const std::string& dataset, const std::string& what, const nlohmann::ordered_json& replay) {
  std::string html =
      "<!doctype html><html><head><meta charset=\"utf-8\"><title>exoservo replay</title><style>body{font-family:"
      "sans-serif;margin:2em;max-width:1100px}td,th{padding:2px 8px;text-align:left}</style></head><body>\n";
  html += "<h1>Replay of " + report::html_escape(dataset) + "</h1>\n<p>" + what + "</p>\n<table>";
  for (const auto& [key, value] : replay.items()) {
    html += "<tr><th>" + report::html_escape(key) + "</th><td>" + report::html_escape(value.dump()) + "</td></tr>";
  }
  return html + "</table>\n";
}


}  // namespace exoservo::apps
