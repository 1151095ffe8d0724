#include "replay_camera_only.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "exoservo/core/statistics.hpp"
#include "exoservo/session/config_paths.hpp"
#include "exoservo/core/error.hpp"
#include "exoservo/datasets/reader.hpp"
#include "exoservo/report/html_report.hpp"
#include "exoservo/report/output_files.hpp"
#include "exoservo/report/svg_plot.hpp"
#include "exoservo/core/measurement_mailbox.hpp"
#include "exoservo/vision/camera_file.hpp"
#include "exoservo/vision/tag_bundle.hpp"
#include "exoservo/vision/tag_tracker.hpp"
#include "exoservo/session/progress_bar.hpp"
#include "exoservo/replay/replay_pacer.hpp"

namespace exoservo::replay {

namespace fs = std::filesystem;
using datasets::from_ns;

namespace {

// What the tracker made of the images: log.csv's rows, the valid positions for the plot, counts.
struct Tracked {
  std::string csv = "t_capture_s,sequence,status,tx_m,ty_m,tz_m,qx,qy,qz,qw,reprojection_px,tag_count,roi\n";
  std::vector<double> t, x_mm, y_mm, z_mm, reprojection_px;
  std::map<std::string, std::uint64_t> statuses;
  std::uint64_t frames = 0;
  double first_t = 0.0, last_t = 0.0, wall_s = 0.0;

  void add(const vision::Frame& frame, const core::PoseMeasurement& m) {
    if (frames++ == 0) {
      first_t = frame.t_capture;
    }
    last_t = frame.t_capture;
    ++statuses[datasets::status_word(m.status)];
    const core::Quaternion q(m.T_cam_tag.linear());
    const core::Vector3 p = m.T_cam_tag.translation();
    // The pose only where it is one: an invalid frame's fields stay empty.
    const std::string pose = m.valid() ? fmt::format("{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}", p.x(), p.y(),
                                                     p.z(), q.x(), q.y(), q.z(), q.w())
                                       : std::string(",,,,,,");
    csv += fmt::format("{:.9f},{},{},{},{:.6g},{},{}\n", frame.t_capture, frame.sequence, datasets::status_word(m.status),
                       pose, m.reprojection_error_px, m.tag_count, m.used_roi ? "roi" : "full");
    if (m.valid()) {
      t.push_back(frame.t_capture);
      x_mm.push_back(p.x() * 1000.0);
      y_mm.push_back(p.y() * 1000.0);
      z_mm.push_back(p.z() * 1000.0);
      reprojection_px.push_back(m.reprojection_error_px);
    }
  }
};

// Every image in capture order. The live loop predicts each frame's pose from the encoders, which
// is what decides a one-tag view's planar ambiguity; here nothing predicts it, so the last pose,
// valid or the better-fitting solution of an ambiguous one, is the next frame's prediction when it
// is fresh: the tracker then goes on by temporal consistency, as a vision-only tracker does.
Tracked track_images(const ReplayRequest& request, vision::TagTracker& tracker, std::uint64_t frames_total) {
  Tracked out;
  std::optional<core::PoseMeasurement> last_pose;
  session::ProgressBar bar(fmt::format("replay {}", fs::path(request.dataset).filename().string()), request.show_progress);
  const auto started = std::chrono::steady_clock::now();
  FramePrefetcher images(request.dataset);
  datasets::StreamReader<datasets::CameraRow> rows(request.dataset, datasets::kCamera);
  datasets::CameraRow row;
  while (rows.next(row)) {
    std::optional<vision::Image> image = images.at(row.t_ns);
    if (!image) {
      throw DatasetError(request.dataset + "/cam0/data.csv line " + std::to_string(rows.line()) + ": no image for " +
                         row.filename);
    }
    vision::Frame frame;
    frame.image = std::move(*image);
    frame.t_capture = from_ns(row.t_ns);
    frame.sequence = row.sequence;
    const std::optional<core::PosePrior> prior =
        last_pose ? std::optional<core::PosePrior>({last_pose->t_capture, last_pose->T_cam_tag}) : std::nullopt;
    const core::PoseMeasurement m = tracker.track(frame, core::fresh_prior(prior, frame.t_capture));
    if (m.valid() || m.status == core::MeasurementStatus::kAmbiguous) {
      last_pose = m;
    }
    out.add(frame, m);
    bar.update(static_cast<double>(out.frames) / static_cast<double>(frames_total));
  }
  bar.finish();
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return out;
}

}  // namespace

ReplayOutcome replay_camera_only(const ReplayRequest& request, const datasets::ExtractedFiles& files) {
  if (request.recorded_measurements) {
    throw InputError("--recorded-measurements: " + request.dataset +
                     " is camera-only (imported): it has no recorded measurements, only images to track");
  }
  for (const auto& [option, value] : {std::pair<const char*, const std::string&>{"--controller", request.controller},
                                      {"--calibration", request.calibration}}) {
    if (!value.empty()) {
      throw InputError(std::string(option) + ": " + request.dataset +
                       " is camera-only (imported): it has no loop to run a controller or a calibration on");
    }
  }
  if (!datasets::has_stream(request.dataset, datasets::kCamera)) {
    throw DatasetError(request.dataset + "/cam0/data.csv: missing (a camera-only dataset is its images)");
  }
  const std::unique_ptr<vision::TagTracker> tracker = make_tracker(
      request, files,
      vision::load_camera(request.intrinsics.empty() ? files.path("intrinsics")
                                                     : session::resolve_config_file("cameras", request.intrinsics)));
  const std::uint64_t frames_total = check_images_present(request.dataset);
  if (frames_total == 0) {
    throw DatasetError(request.dataset + "/cam0/data.csv: no images to track");
  }
  const Tracked tracked = track_images(request, *tracker, frames_total);

  const double duration = tracked.last_t - tracked.first_t;
  const double median_px = core::median(tracked.reprojection_px);
  nlohmann::ordered_json replay;
  replay["mode"] = "tracker on a camera-only dataset";
  replay["camera_only"] = true;
  replay["frames_tracked"] = tracked.frames;
  replay["valid"] = tracked.t.size();
  replay["detection_rate"] = static_cast<double>(tracked.t.size()) / static_cast<double>(tracked.frames);
  replay["statuses"] = tracked.statuses;
  replay["reprojection_px_median"] = median_px;
  replay["real_time_factor"] = tracked.wall_s > 0 && duration > 0 ? duration / tracked.wall_s : 0.0;
  nlohmann::ordered_json j;
  j["schema"] = "exoservo.metrics/1";
  j["dataset"] = request.dataset;
  j["duration_s"] = duration;
  j["replay"] = replay;
  j["timing"] = {{"wall_s", tracked.wall_s}};

  std::string html = replay_html_head(request.dataset,
                                      "<b>Camera only</b>: an imported video or image folder; the tracker ran on every "
                                      "image. There is no robot, no loop and no truth here: the figures are the "
                                      "tracker's.",
                                      replay);
  html += report::line_plot({{"x", tracked.t, tracked.x_mm, "#1f77b4", false},
                             {"y", tracked.t, tracked.y_mm, "#ff7f0e", false},
                             {"z", tracked.t, tracked.z_mm, "#2ca02c", false}},
                            {"The bundle's position in the camera frame (valid poses)", "capture time (s)", "mm"});
  html += "</body></html>\n";

  report::prepare_output_dir(request.out_dir);  // only now: a replay that failed left nothing there
  report::write_file_atomically(request.out_dir + "/log.csv", tracked.csv);
  report::write_file_atomically(request.out_dir + "/report.html", html);
  report::write_file_atomically(request.out_dir + "/metrics.json", j.dump(2) + "\n");
  return {j.dump(2) + "\n"};
}

}  // namespace exoservo::replay
