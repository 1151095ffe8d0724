#include "exoservo/calibrate/calibrate_extrinsics.hpp"

#include <fmt/core.h>

#include <cmath>
#include <deque>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>

#include "exoservo/calibrate/calibrate_intrinsics.hpp"
#include "exoservo/session/config_paths.hpp"
#include "exoservo/calibration/calibration_file.hpp"
#include "exoservo/calibration/extrinsics.hpp"
#include "exoservo/core/error.hpp"
#include "exoservo/datasets/meta.hpp"
#include "exoservo/datasets/reader.hpp"
#include "exoservo/kinematics/robot_file.hpp"
#include "exoservo/report/output_files.hpp"
#include "exoservo/vision/camera_file.hpp"
#include "exoservo/vision/tag_tracker.hpp"
#include "exoservo/datasets/extracted_files.hpp"
#include "exoservo/session/session_file.hpp"

namespace exoservo::calibrate {
namespace {

namespace fs = std::filesystem;

// Stillness is judged on the encoders' readings over this long before a frame, not on the
// recorded velocity: that is an estimate (the drive's filtered difference, or the joint observer's),
// and either flickers by a few hundredths of a rad/s where a count flips at rest.
constexpr double kStillWindow_s = 0.2;

// Each joint's encoder step: the smallest change of its reading in the recording (a count; 0 for
// a joint that never moved). A reading that flips by one count at rest is not motion.
core::Vector7 encoder_steps(const std::string& dataset) {
  datasets::StreamReader<datasets::JointRow> joints(dataset, datasets::kJoints);
  datasets::JointRow row;
  core::Vector7 step = core::Vector7::Constant(std::numeric_limits<double>::infinity());
  std::optional<core::Vector7> last;
  while (joints.next(row)) {
    if (last) {
      const core::Vector7 change = (row.q - *last).cwiseAbs();
      for (int j = 0; j < core::kDof; ++j) {
        if (change[j] > 0.0) {
          step[j] = std::min(step[j], change[j]);
        }
      }
    }
    last = row.q;
  }
  return step.unaryExpr([](double v) { return std::isfinite(v) ? v : 0.0; });
}

// The frames of the dwells: each image captured while every joint was still, with the encoders'
// angles at its capture and the bundle's tags' corners. Still frames within half a degree of the
// dwell's first are that dwell (a moving frame between two still ones does not start a new dwell).
std::vector<calibration::ExtrinsicsFrame> dwell_frames(const std::string& dataset, vision::TagTracker& tracker,
                                                       const vision::TagBundle& bundle, double still_rad_s,
                                                       bool show_progress, int& images) {
  datasets::StreamReader<datasets::CameraRow> camera(dataset, datasets::kCamera);
  datasets::StreamReader<datasets::JointRow> joints(dataset, datasets::kJoints);
  datasets::CameraRow image_row;
  datasets::JointRow joint_row;
  bool have_joint = joints.next(joint_row);
  std::deque<datasets::JointRow> window;  // the joint rows of the last kStillWindow_s
  const std::int64_t window_ns = datasets::to_ns(kStillWindow_s);
  const auto keep = [&](const datasets::JointRow& row) {  // once: the next image may share its tick
    if (window.empty() || window.back().t_ns != row.t_ns) {
      window.push_back(row);
    }
    while (window.front().t_ns < row.t_ns - window_ns) {  // bounded through a long gap between images
      window.pop_front();
    }
  };
  // Still: over the window, no reading moved more than still_rad_s would, plus one count.
  const core::Vector7 allowed = encoder_steps(dataset).array() + still_rad_s * kStillWindow_s;
  std::vector<calibration::ExtrinsicsFrame> frames;
  int dwell = -1;
  core::Vector7 dwell_q = core::Vector7::Constant(1e9);
  images = 0;
  while (camera.next(image_row)) {
    ++images;
    // Up to the joint row of the tick the image was captured in.
    while (have_joint && joint_row.t_ns < image_row.t_ns) {
      keep(joint_row);
      have_joint = joints.next(joint_row);
    }
    if (!have_joint) {
      break;  // a recording's images beyond its last joint row
    }
    keep(joint_row);  // the image's own tick
    if (joint_row.t_ns - window.front().t_ns < window_ns - datasets::to_ns(0.001)) {
      continue;  // not yet a whole window of rows (the recording's start)
    }
    core::Vector7 low = joint_row.q;
    core::Vector7 high = joint_row.q;
    for (const datasets::JointRow& row : window) {
      low = low.cwiseMin(row.q);
      high = high.cwiseMax(row.q);
    }
    if (((high - low).array() > allowed.array()).any()) {
      continue;
    }
    if ((joint_row.q - dwell_q).cwiseAbs().maxCoeff() > core::deg_to_rad(0.5)) {
      ++dwell;
      dwell_q = joint_row.q;
    }
    vision::Frame frame;
    frame.image = vision::load_image(dataset + "/" + datasets::kCamera + "/data/" + image_row.filename);
    frame.t_capture = datasets::from_ns(image_row.t_ns);
    frame.sequence = image_row.sequence;
    calibration::ExtrinsicsFrame f;
    f.name = image_row.filename;
    f.q = joint_row.q;
    f.dwell = dwell;
    for (const core::TagObservation& tag : tracker.detect_all(frame, bundle.tags.front().size)) {
      if (bundle.find(tag.id) >= 0) {
        f.tags.push_back({tag.id, tag.corners});
      }
    }
    if (!f.tags.empty()) {
      frames.push_back(f);
    }
    if (show_progress && images % 30 == 0) {
      fmt::print(stderr, "calibrate extrinsics: {} images read, {} still frames with tags\n", images, frames.size());
    }
  }
  return frames;
}

}  // namespace

std::string run_calibrate_extrinsics(const ExtrinsicsRequest& request) {
  const fs::path out(request.out);
  if (out.extension() != ".yaml" && out.extension() != ".yml") {
    throw InputError("--out " + request.out + ": expected a .yaml calibration file");
  }
  const std::string json_path = companion_path(request.out, ".json");
  for (const std::string& path : {request.out, json_path}) {
    if (fs::exists(path)) {
      throw InputError("--out: " + path + " exists; remove it or choose another name (nothing was overwritten)");
    }
  }
  const datasets::DatasetMeta meta = datasets::read_meta(request.dataset);
  if (!datasets::has_stream(request.dataset, datasets::kCamera) || !datasets::has_stream(request.dataset, datasets::kJoints)) {
    throw DatasetError(request.dataset + ": a calibration dataset needs images (cam0/) and encoders (joints/): record "
                       "the plan with the rendered camera (sim --record) or the live camera");
  }
  const datasets::ExtractedFiles files(request.dataset, meta);
  const kinematics::RobotModel robot = kinematics::load_robot_model(files.path("robot"));
  const session::SessionFile session_file = session::load_session_file(files.self_contained_session());
  const control::NominalModel nominal = control::make_nominal_model(robot, session_file.loop.nominal);
  const std::string intrinsics_path =
      request.intrinsics.empty() ? files.path("intrinsics") : session::resolve_config_file("cameras", request.intrinsics);
  const vision::CameraModel camera = vision::load_camera(intrinsics_path);
  const vision::TagBundle bundle = vision::load_bundle(files.path("bundle"));
  vision::TagTracker tracker(camera, bundle, vision::load_detector_config(files.path("tracker")));

  int images = 0;
  const std::vector<calibration::ExtrinsicsFrame> frames =
      dwell_frames(request.dataset, tracker, bundle, request.still_rad_s, request.show_progress, images);
  calibration::ExtrinsicsOptions options;
  options.kinematics = request.kinematics;
  const calibration::ExtrinsicsResult r = calibration::calibrate_extrinsics(nominal.model, camera, bundle, frames, options);

  calibration::CalibrationFile file = calibration::calibration_from(
      r, camera, request.intrinsics.empty() ? std::string("the dataset's intrinsics") : intrinsics_path,
      request.dataset, datasets::utc_now());
  file.robot = nominal.model.name;
  nlohmann::ordered_json j;
  j["schema"] = "exoservo.extrinsics/1";
  j["dataset"] = request.dataset;
  j["images"] = images;
  j["frames_used"] = r.frames;
  j["dwells"] = r.dwells;
  j["corners"] = r.corners;
  j["rms_px"] = r.rms_px;
  j["holdout"] = {{"dwells", r.holdout_dwells}, {"rms_px", r.holdout_rms_px}};
  nlohmann::ordered_json parameters = nlohmann::ordered_json::array();
  for (const calibration::EstimatedParameter& p : r.parameters) {
    parameters.push_back({{"name", p.name}, {"unit", p.unit}, {"nominal", p.nominal}, {"value", p.value},
                          {"sigma", p.sigma}, {"determined", p.determined}});
  }
  j["parameters"] = parameters;
  j["singular_values"] = r.singular_values;
  j["warnings"] = r.warnings;
  nlohmann::ordered_json per_frame = nlohmann::ordered_json::array();
  for (std::size_t f = 0; f < frames.size(); ++f) {
    per_frame.push_back({{"name", frames[f].name}, {"dwell", frames[f].dwell}, {"rms_px", r.frame_rms_px[f]}});
  }
  j["frames"] = per_frame;
  report::write_files_together({{request.out, calibration::calibration_yaml(file)}, {json_path, j.dump(2) + "\n"}});

  std::string text = fmt::format(
      "extrinsics{} of {}: {} still frames with tags in {} dwells (of {} images), {} corners → {}\n"
      "  reprojection RMS {:.3f} px; hold-out ({} dwells left out of the fit) {:.3f} px\n",
      request.kinematics ? " and kinematics" : "", request.dataset, r.frames, r.dwells, images, r.corners,
      request.out, r.rms_px, r.holdout_dwells, r.holdout_rms_px);
  for (const calibration::EstimatedParameter& p : r.parameters) {
    const double scale = p.unit == "m" ? 1000.0 : 180.0 / core::kPi;
    text += p.determined ? fmt::format("  {:<18} {:>10.3f} ± {:.3f} {}\n", p.name, p.value * scale, p.sigma * scale,
                                       p.unit == "m" ? "mm" : "°")
                         : fmt::format("  {:<18} held at {:.3f} {} (not determined by these dwells)\n", p.name,
                                       p.value * scale, p.unit == "m" ? "mm" : "°");
  }
  for (const std::string& w : r.warnings) {
    text += "  warning: " + w + "\n";
  }
  text += "  also written: " + json_path + "\n";
  return text;
}

}  // namespace exoservo::calibrate
