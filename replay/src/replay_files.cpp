#include "replay_files.hpp"

#include <nlohmann/json.hpp>

#include "exoservo/session/config_paths.hpp"
#include "exoservo/core/config_node.hpp"
#include "exoservo/core/error.hpp"
#include "exoservo/datasets/reader.hpp"
#include "exoservo/report/html_report.hpp"
#include "exoservo/vision/camera_file.hpp"
#include "exoservo/vision/tag_bundle.hpp"
#include "exoservo/vision/tag_tracker.hpp"
#include "exoservo/replay/replay_session.hpp"

namespace exoservo::replay {

namespace fs = std::filesystem;

std::unique_ptr<vision::TagTracker> make_tracker(const ReplayRequest& request, const datasets::ExtractedFiles& files,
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


}  // namespace exoservo::replay
