// exoservo detect IMAGE|FOLDER|VIDEO --intrinsics FILE --tag-size M [--family F] [--bundle FILE]
// [--json]: every tag in every frame, with its pose, and the bundle's pose.
#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "exoservo/session/config_paths.hpp"
#include "exoservo/core/error.hpp"
#include "exoservo/vision/camera_file.hpp"
#include "exoservo/vision/frame_source.hpp"
#include "exoservo/vision/tag_tracker.hpp"

namespace exoservo::apps {
namespace {

struct DetectOptions {
  std::string input;
  std::string intrinsics;
  double tag_size = 0.0;
  std::string family = "36h11";
  std::string bundle;
  bool json = false;
};

nlohmann::ordered_json pose_json(const core::Isometry3& T) {
  const Eigen::Quaterniond q(T.linear());
  const core::Vector3 t = T.translation();
  return {{"translation", {t.x(), t.y(), t.z()}}, {"quaternion", {q.w(), q.x(), q.y(), q.z()}}};
}

std::string pose_text(const core::Isometry3& T) {
  const Eigen::Quaterniond q(T.linear());
  const core::Vector3 t = T.translation();
  return fmt::format("t = ({:.4f}, {:.4f}, {:.4f}) m, q = ({:.4f}, {:.4f}, {:.4f}, {:.4f})", t.x(), t.y(), t.z(), q.w(),
                     q.x(), q.y(), q.z());
}

// One frame's tags and bundle pose as a JSON line (--json).
std::string frame_json(const vision::Frame& frame, const std::vector<core::TagObservation>& tags,
                       const std::optional<core::PoseMeasurement>& m, const vision::TagBundle& bundle) {
  nlohmann::ordered_json line;
  line["frame"] = frame.sequence;
  line["t"] = frame.t_capture;
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const core::TagObservation& tag : tags) {
    nlohmann::ordered_json corners = nlohmann::ordered_json::array();
    for (const core::Vector2& c : tag.corners) {
      corners.push_back({c.x(), c.y()});
    }
    list.push_back({{"id", tag.id},
                    {"corners", corners},
                    {"T_cam_tag", pose_json(tag.T_cam_tag)},
                    {"reprojection_error_px", tag.reprojection_error_px},
                    {"decision_margin", tag.decision_margin}});
  }
  line["tags"] = list;
  if (m) {
    nlohmann::ordered_json ids = nlohmann::ordered_json::array();
    for (int i = 0; i < m->tag_count; ++i) {
      ids.push_back(m->tags[static_cast<std::size_t>(i)].id);
    }
    nlohmann::ordered_json b = {
        {"name", bundle.name}, {"valid", m->valid()}, {"status", core::to_string(m->status)}};
    if (m->tag_count > 0) {
      b["T_cam_bundle"] = pose_json(m->T_cam_tag);
      b["reprojection_error_px"] = m->reprojection_error_px;
      b["ambiguity_ratio"] = m->ambiguity_ratio;
    }
    b["tags"] = ids;
    line["bundle"] = b;
  } else {
    line["bundle"] = nullptr;
  }
  return line.dump();
}

// One frame's tags and bundle pose as text.
void print_frame(const vision::Frame& frame, const std::vector<core::TagObservation>& tags,
                 const std::optional<core::PoseMeasurement>& m, const vision::TagBundle& bundle) {
  fmt::print("frame {} (t = {:.3f} s): {} tag{}\n", frame.sequence, frame.t_capture, tags.size(),
             tags.size() == 1 ? "" : "s");
  for (const core::TagObservation& tag : tags) {
    fmt::print("  tag {}: corners", tag.id);
    for (const core::Vector2& c : tag.corners) {
      fmt::print(" ({:.2f}, {:.2f})", c.x(), c.y());
    }
    fmt::print("\n    T_cam_tag {}; reprojection {:.3f} px; decision margin {:.1f}\n", pose_text(tag.T_cam_tag),
               tag.reprojection_error_px, tag.decision_margin);
  }
  if (m) {
    fmt::print("  bundle {}: {}", bundle.name, core::to_string(m->status));
    if (m->tag_count > 0) {
      fmt::print(", {} tag(s), {}; reprojection {:.3f} px", m->tag_count, pose_text(m->T_cam_tag),
                 m->reprojection_error_px);
    }
    fmt::print("\n");
  }
}

int run_detect(const DetectOptions& o) {
  if (!(o.tag_size > 0.0) || o.tag_size > 2.0) {
    throw InputError("--tag-size: expected a tag size in metres, in (0, 2], got " + std::to_string(o.tag_size));
  }
  const vision::CameraModel camera = vision::load_camera(o.intrinsics);
  vision::TagBundle bundle = o.bundle.empty() ? vision::single_tag_bundle(0, o.tag_size, o.family)
                                              : vision::load_bundle(session::resolve_config_file("bundles", o.bundle));
  const bool has_bundle = !o.bundle.empty();
  if (!vision::known_family(o.family)) {
    throw InputError("--family: unknown tag family '" + o.family + "' (known: 36h11, 25h9, 16h5, circle21h7)");
  }
  if (has_bundle && bundle.family != o.family && o.family != "36h11") {
    throw InputError("--family " + o.family + " differs from the bundle's family " + bundle.family);
  }
  vision::TagTracker tracker(camera, bundle);
  auto source = vision::open_frame_source(o.input, camera.rate_hz);
  int frames = 0;
  while (auto frame = source->next()) {
    ++frames;
    const std::vector<core::TagObservation> tags = tracker.detect_all(*frame, o.tag_size);
    const std::optional<core::PoseMeasurement> m =
        has_bundle ? std::optional<core::PoseMeasurement>(tracker.track(*frame)) : std::nullopt;
    if (o.json) {
      fmt::print("{}\n", frame_json(*frame, tags, m, bundle));
    } else {
      print_frame(*frame, tags, m, bundle);
    }
  }
  if (frames == 0) {
    throw InputError(o.input + ": no frames");
  }
  return kExitOk;
}

}  // namespace

Command add_detect_command(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("detect", "Detect AprilTags and the tag bundle's pose in images or video");
  auto o = std::make_shared<DetectOptions>();
  sub->add_option("input", o->input,
                  "An image, a folder of images, a video file or a camera (v4l2:/dev/video0, kinect)")
      ->required();
  sub->add_option("--intrinsics", o->intrinsics, "Camera intrinsics (OpenCV YAML/XML or ROS camera_info)")->required();
  sub->add_option("--tag-size", o->tag_size, "Side of the tags' black square, m")->required();
  sub->add_option("--family", o->family, "Tag family (36h11, 25h9, 16h5, circle21h7)")->capture_default_str();
  sub->add_option("--bundle", o->bundle, "Tag bundle name or file: also solve the bundle's pose");
  sub->add_flag("--json", o->json, "One JSON object per frame, one per line");
  return {sub, [o]() { return run_detect(*o); }};
}

}  // namespace exoservo::apps
