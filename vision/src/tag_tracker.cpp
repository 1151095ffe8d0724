#include "exoservo/vision/tag_tracker.hpp"

#include <apriltag/apriltag.h>
#include <apriltag/tag16h5.h>
#include <apriltag/tag25h9.h>
#include <apriltag/tag36h11.h>
#include <apriltag/tagCircle21h7.h>
#include <visp3/core/vpImage.h>
#include <visp3/detection/vpDetectorAprilTag.h>

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>

#include "corner_refinement.hpp"
#include "exoservo/core/config_node.hpp"
#include "exoservo/core/error.hpp"
#include "opencv_conversions.hpp"

namespace exoservo::vision {
namespace {

using core::Isometry3;
using core::MeasurementStatus;
using core::PoseMeasurement;

vpDetectorAprilTag::vpAprilTagFamily visp_family(const std::string& f) {
  if (f == "25h9") {
    return vpDetectorAprilTag::TAG_25h9;
  }
  if (f == "16h5") {
    return vpDetectorAprilTag::TAG_16h5;
  }
  if (f == "circle21h7") {
    return vpDetectorAprilTag::TAG_CIRCLE21h7;
  }
  return vpDetectorAprilTag::TAG_36h11;
}

apriltag_family_t* create_family(const std::string& f) {
  if (f == "25h9") {
    return tag25h9_create();
  }
  if (f == "16h5") {
    return tag16h5_create();
  }
  if (f == "circle21h7") {
    return tagCircle21h7_create();
  }
  return tag36h11_create();
}

void destroy_family(const std::string& f, apriltag_family_t* fam) {
  if (f == "25h9") {
    tag25h9_destroy(fam);
  } else if (f == "16h5") {
    tag16h5_destroy(fam);
  } else if (f == "circle21h7") {
    tagCircle21h7_destroy(fam);
  } else {
    tag36h11_destroy(fam);
  }
}

double rotation_angle(const Isometry3& a, const Isometry3& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

Isometry3 to_isometry(const cv::Mat& rvec, const cv::Mat& tvec) {
  cv::Mat R;
  cv::Rodrigues(rvec, R);
  Eigen::Matrix3d Re;
  cv::cv2eigen(R, Re);
  Isometry3 T = Isometry3::Identity();
  T.linear() = Re;
  T.translation() = core::Vector3(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2));
  return T;
}

void to_rvec_tvec(const Isometry3& T, cv::Mat& rvec, cv::Mat& tvec) {
  cv::Mat R;
  cv::eigen2cv(Eigen::Matrix3d(T.linear()), R);
  cv::Rodrigues(R, rvec);
  tvec = (cv::Mat_<double>(3, 1) << T.translation().x(), T.translation().y(), T.translation().z());
}

struct Detection {
  int bundle_index = -1;
  int id = -1;
  std::array<core::Vector2, 4> corners;      // distorted pixels
  std::array<core::Vector2, 4> undistorted;  // ideal-pinhole pixels
};

struct Candidate {
  Isometry3 T_cam_ee;
  double error_px = 0.0;
};

// Gray view of a well-formed image (no copy when it is gray already).
cv::Mat gray_of(const Image& image) {
  const cv::Mat input = as_mat(image);
  if (image.channels == 1) {
    return input;
  }
  cv::Mat gray;
  cv::cvtColor(input, gray, image.channels == 3 ? cv::COLOR_BGR2GRAY : cv::COLOR_BGRA2GRAY);
  return gray;
}

}  // namespace

struct TagTracker::Impl {
  explicit Impl(const std::string& family_name) : detector(visp_family(family_name)), family(family_name) {
    apriltag_family = create_family(family_name);
  }
  ~Impl() { destroy_family(family, apriltag_family); }

  vpDetectorAprilTag detector;
  std::string family;
  apriltag_family_t* apriltag_family = nullptr;
  vpImage<unsigned char> visp_image;
  bool has_last = false;
  Isometry3 last_pose = Isometry3::Identity();
  double last_time = 0.0;

  // Runs the detector on the rectangle; keeps the bundle's tags (or all of the family's), in
  // full-image pixels, corners refined and undistorted.
  std::vector<Detection> detect_in(const cv::Mat& gray, const cv::Rect& rect, float decimate, const TagBundle& bundle,
                                   bool only_bundle, const CameraModel& camera) {
    std::vector<Detection> found;
    detector.setAprilTagQuadDecimate(decimate);
    const cv::Mat roi = gray(rect);
    visp_image.resize(static_cast<unsigned int>(rect.height), static_cast<unsigned int>(rect.width));
    for (int y = 0; y < rect.height; ++y) {
      std::memcpy(visp_image[static_cast<unsigned int>(y)], roi.ptr<std::uint8_t>(y),
                  static_cast<std::size_t>(rect.width));
    }
    detector.detect(visp_image);
    const std::vector<int> ids = detector.getTagsId();
    const std::vector<std::vector<vpImagePoint>> corners = detector.getTagsCorners();
    for (std::size_t i = 0; i < ids.size() && i < corners.size(); ++i) {
      const int index = bundle.find(ids[i]);
      if ((only_bundle && index < 0) || corners[i].size() != 4 ||
          std::any_of(found.begin(), found.end(), [&](const Detection& d) { return d.id == ids[i]; })) {
        continue;  // not ours, malformed, or a second copy of an id (ignored, never averaged in)
      }
      Detection d;
      d.bundle_index = index;
      d.id = ids[i];
      for (int k = 0; k < 4; ++k) {
        // apriltag (and the copy inside ViSP) puts pixel centres at (0.5, 0.5), OpenCV and this
        // camera model at (0, 0) (AprilRobotics/apriltag#121): shift by half a pixel.
        const vpImagePoint& c = corners[i][static_cast<std::size_t>(k)];
        d.corners[static_cast<std::size_t>(k)] = core::Vector2(c.get_u() - 0.5 + rect.x, c.get_v() - 0.5 + rect.y);
        d.undistorted[static_cast<std::size_t>(k)] = camera.undistort_pixel(d.corners[static_cast<std::size_t>(k)]);
      }
      const RefinedCorners refined = refine_corners(gray, d.corners, apriltag_family->width_at_border, camera);
      if (refined.ok) {
        d.corners = refined.distorted;
        d.undistorted = refined.undistorted;
      }
      found.push_back(d);
    }
    return found;
  }
};

DetectorConfig load_detector_config(const std::string& path) {
  const core::ConfigNode root = core::ConfigNode::load_file(path);
  root.allow_only({"detector"});
  const core::ConfigNode d = root.at("detector");
  d.allow_only({"decimate", "roi_decimate", "threads", "sharpening", "roi_tracking", "roi_margin", "roi_min_margin_px",
                "temporal_window_s", "max_rotation_rate_deg_s", "ambiguity_factor", "ambiguity_slack_px",
                "max_reprojection_px"});
  DetectorConfig c;
  c.decimate = static_cast<float>(d.at("decimate").as_double_in(1.0, 8.0));
  c.roi_decimate = static_cast<float>(d.at("roi_decimate").as_double_in(1.0, 8.0));
  c.threads = d.at("threads").as_int_in(1, 64);
  c.sharpening = d.at("sharpening").as_double_in(0.0, 1.0);
  c.roi_tracking = d.at("roi_tracking").as_bool();
  c.roi_margin = d.at("roi_margin").as_double_in(0.0, 5.0);
  c.roi_min_margin_px = d.at("roi_min_margin_px").as_int_in(0, 1000);
  c.temporal_window_s = d.at("temporal_window_s").as_double_in(0.0, 10.0);
  c.max_rotation_rate = core::deg_to_rad(d.at("max_rotation_rate_deg_s").as_double_in(1.0, 10000.0));
  c.ambiguity_factor = d.at("ambiguity_factor").as_double_in(1.0, 10.0);
  c.ambiguity_slack_px = d.at("ambiguity_slack_px").as_double_in(0.0, 10.0);
  c.max_reprojection_px = d.at("max_reprojection_px").as_double_in(0.01, 100.0);
  return c;
}

TagTracker::TagTracker(CameraModel camera, TagBundle bundle, DetectorConfig config)
    : camera_(std::move(camera)), bundle_(std::move(bundle)), config_(config) {
  camera_.validate("camera " + camera_.name);
  if (bundle_.tags.empty() || static_cast<int>(bundle_.tags.size()) > core::PoseMeasurement::kMaxTags) {
    throw InputError("tag bundle '" + bundle_.name + "' must have 1 to 8 tags");
  }
  if (!known_family(bundle_.family)) {
    throw InputError("unknown tag family '" + bundle_.family + "'");
  }
  impl_ = std::make_unique<Impl>(bundle_.family);
  impl_->detector.setAprilTagNbThreads(config_.threads);
  impl_->detector.setAprilTagDecodeSharpening(config_.sharpening);
  impl_->detector.setAprilTagRefineEdges(true);
}

TagTracker::~TagTracker() = default;

void TagTracker::reset() { impl_->has_last = false; }

namespace {

// Bilinear sample of an 8-bit gray image; 0 outside.
double sample(const cv::Mat& gray, double u, double v) {
  const int x0 = static_cast<int>(std::floor(u));
  const int y0 = static_cast<int>(std::floor(v));
  if (x0 < 0 || y0 < 0 || x0 + 1 >= gray.cols || y0 + 1 >= gray.rows) {
    return 0.0;
  }
  const double fx = u - x0;
  const double fy = v - y0;
  const auto at = [&](int x, int y) { return static_cast<double>(gray.at<std::uint8_t>(y, x)); };
  return (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) +
         fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
}

// apriltag's decision margin, recomputed because ViSP 3.5 does not report it, the way
// apriltag.c's quad_decode defines it: each data bit is sampled at its cell centre through the
// tag's homography, less a threshold halfway between the black border and the white ring around
// it; the grid of those differences is sharpened (3×3 Laplacian, decode_sharpening) and the
// margin is the smaller of the mean white and the mean black distance from the threshold.
// Intensities 0–255. Tested against apriltag's own value on the same frames.
double decision_margin(const cv::Mat& gray, const std::array<core::Vector2, 4>& corners,
                       const apriltag_family_t& family, double sharpening) {
  // Tag coordinates (−1..1 over the black border's outer square) to pixels, corners in p[] order.
  const std::vector<cv::Point2f> from = {{-1, 1}, {1, 1}, {1, -1}, {-1, -1}};
  std::vector<cv::Point2f> to;
  for (const auto& c : corners) {
    to.emplace_back(static_cast<float>(c.x()), static_cast<float>(c.y()));
  }
  const cv::Mat H = cv::getPerspectiveTransform(from, to);
  const double n = family.width_at_border;
  const auto value_at_cell = [&](double cx, double cy) {  // cell coordinates, 0..n over the border square
    const double tx = 2.0 * (cx / n - 0.5);
    const double ty = 2.0 * (cy / n - 0.5);
    const double w = H.at<double>(2, 0) * tx + H.at<double>(2, 1) * ty + H.at<double>(2, 2);
    const double u = (H.at<double>(0, 0) * tx + H.at<double>(0, 1) * ty + H.at<double>(0, 2)) / w;
    const double v = (H.at<double>(1, 0) * tx + H.at<double>(1, 1) * ty + H.at<double>(1, 2)) / w;
    return sample(gray, u, v);
  };
  // The black ring of border cells and the white ring just outside it set the threshold.
  double inner = 0.0;
  double outer = 0.0;
  int count = 0;
  for (int k = 0; k < family.width_at_border; ++k) {
    const double c = k + 0.5;
    inner += value_at_cell(c, 0.5) + value_at_cell(c, n - 0.5) + value_at_cell(0.5, c) + value_at_cell(n - 0.5, c);
    outer += value_at_cell(c, -0.5) + value_at_cell(c, n + 0.5) + value_at_cell(-0.5, c) + value_at_cell(n + 0.5, c);
    count += 4;
  }
  const double threshold = 0.5 * (inner + outer) / count;
  const int size = family.total_width;
  const int offset = (size - family.width_at_border) / 2;
  std::vector<double> values(static_cast<std::size_t>(size * size), 0.0);
  for (std::uint32_t i = 0; i < family.nbits; ++i) {
    const int x = static_cast<int>(family.bit_x[i]);
    const int y = static_cast<int>(family.bit_y[i]);
    values[static_cast<std::size_t>((y + offset) * size + x + offset)] = value_at_cell(x + 0.5, y + 0.5) - threshold;
  }
  std::vector<double> sharpened(values.size(), 0.0);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      double laplacian = 4.0 * values[static_cast<std::size_t>(y * size + x)];
      for (const auto& [dx, dy] : {std::pair{-1, 0}, std::pair{1, 0}, std::pair{0, -1}, std::pair{0, 1}}) {
        if (x + dx >= 0 && x + dx < size && y + dy >= 0 && y + dy < size) {
          laplacian -= values[static_cast<std::size_t>((y + dy) * size + x + dx)];
        }
      }
      sharpened[static_cast<std::size_t>(y * size + x)] =
          values[static_cast<std::size_t>(y * size + x)] + sharpening * laplacian;
    }
  }
  double white = 0.0;
  double black = 0.0;
  int whites = 0;
  int blacks = 0;
  for (std::uint32_t i = 0; i < family.nbits; ++i) {
    const double v = sharpened[static_cast<std::size_t>((static_cast<int>(family.bit_y[i]) + offset) * size +
                                                        static_cast<int>(family.bit_x[i]) + offset)];
    if (v > 0.0) {
      white += v;
      ++whites;
    } else {
      black -= v;
      ++blacks;
    }
  }
  if (whites == 0 || blacks == 0) {
    return 0.0;
  }
  return std::min(white / whites, black / blacks);
}

// Both planar (IPPE) solutions for one tag: its corners in the tag frame, the detection's
// undistorted corners, and the poses of the tag in the camera (none for a degenerate quad).
struct PlanarSolutions {
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  std::vector<cv::Mat> rvecs;
  std::vector<cv::Mat> tvecs;
};

PlanarSolutions planar_solutions(const BundleTag& tag, const Detection& d, const cv::Mat& K) {
  PlanarSolutions p;
  const auto corners = tag.corners_tag();
  for (std::size_t k = 0; k < 4; ++k) {
    p.object.emplace_back(corners[k].x(), corners[k].y(), corners[k].z());
    p.image.emplace_back(d.undistorted[k].x(), d.undistorted[k].y());
  }
  try {
    cv::solvePnPGeneric(p.object, p.image, K, cv::Mat(), p.rvecs, p.tvecs, false, cv::SOLVEPNP_IPPE);
  } catch (const cv::Exception&) {
    p.rvecs.clear();
    p.tvecs.clear();
  }
  return p;
}

}  // namespace

core::PoseMeasurement TagTracker::track(const Frame& frame, const std::optional<Isometry3>& prior) {
  PoseMeasurement m;
  m.t_capture = frame.t_capture;
  m.sequence = frame.sequence;
  if (!frame.image.problem().empty() || frame.image.width != camera_.width || frame.image.height != camera_.height) {
    m.status = MeasurementStatus::kBadFrame;
    return m;
  }
  const cv::Mat gray = gray_of(frame.image);

  // The pose to predict from: the caller's prior, else the last good pose if recent.
  std::optional<Isometry3> reference = prior;
  if (!reference && impl_->has_last && frame.t_capture - impl_->last_time <= config_.temporal_window_s &&
      frame.t_capture >= impl_->last_time) {
    reference = impl_->last_pose;
  }

  std::vector<Detection> detections;
  if (config_.roi_tracking && reference) {
    // The predicted tags' bounding box, grown by the margin.
    double u0 = 1e9;
    double v0 = 1e9;
    double u1 = -1e9;
    double v1 = -1e9;
    bool in_front = true;
    for (const BundleTag& tag : bundle_.tags) {
      for (const core::Vector3& c : tag.corners_tag()) {
        const core::Vector3 p = *reference * (tag.T_ee_tag * c);
        in_front = in_front && p.z() > 0.05;
        const core::Vector2 px = camera_.project(p);
        u0 = std::min(u0, px.x());
        v0 = std::min(v0, px.y());
        u1 = std::max(u1, px.x());
        v1 = std::max(v1, px.y());
      }
    }
    if (in_front) {
      const double margin =
          std::max<double>(config_.roi_min_margin_px, config_.roi_margin * std::max(u1 - u0, v1 - v0));
      const int x0 = std::clamp(static_cast<int>(std::floor(u0 - margin)), 0, camera_.width - 1);
      const int y0 = std::clamp(static_cast<int>(std::floor(v0 - margin)), 0, camera_.height - 1);
      const int x1 = std::clamp(static_cast<int>(std::ceil(u1 + margin)), 0, camera_.width);
      const int y1 = std::clamp(static_cast<int>(std::ceil(v1 + margin)), 0, camera_.height);
      if (x1 - x0 >= 16 && y1 - y0 >= 16 && (x1 - x0) * (y1 - y0) < camera_.width * camera_.height / 2) {
        detections =
            impl_->detect_in(gray, cv::Rect(x0, y0, x1 - x0, y1 - y0), config_.roi_decimate, bundle_, true, camera_);
        m.used_roi = !detections.empty();
      }
    }
  }
  if (detections.empty()) {
    detections =
        impl_->detect_in(gray, cv::Rect(0, 0, camera_.width, camera_.height), config_.decimate, bundle_, true, camera_);
  }
  if (detections.empty()) {
    m.status = MeasurementStatus::kNoTags;
    return m;
  }

  // All visible corners, in the bundle (end-effector) frame, for the joint solution.
  const cv::Mat K = (cv::Mat_<double>(3, 3) << camera_.fx, 0, camera_.cx, 0, camera_.fy, camera_.cy, 0, 0, 1);
  std::vector<cv::Point3d> object_ee;
  std::vector<cv::Point2d> image_ideal;
  for (const Detection& d : detections) {
    const BundleTag& tag = bundle_.tags[static_cast<std::size_t>(d.bundle_index)];
    const auto corners = tag.corners_tag();
    for (std::size_t k = 0; k < 4; ++k) {
      const core::Vector3 p = tag.T_ee_tag * corners[k];
      object_ee.emplace_back(p.x(), p.y(), p.z());
      image_ideal.emplace_back(d.undistorted[k].x(), d.undistorted[k].y());
    }
  }
  // Reprojection through the full (distorting) camera model against the detected corners.
  const auto rms_error = [&](const Isometry3& T_cam_ee) {
    double sum = 0.0;
    int n = 0;
    for (const Detection& d : detections) {
      const BundleTag& tag = bundle_.tags[static_cast<std::size_t>(d.bundle_index)];
      const auto corners = tag.corners_tag();
      for (std::size_t k = 0; k < 4; ++k) {
        const core::Vector3 p = T_cam_ee * (tag.T_ee_tag * corners[k]);
        sum += p.z() > 0 ? (camera_.project(p) - d.corners[k]).squaredNorm() : 1e6;
        ++n;
      }
    }
    return std::sqrt(sum / n);
  };

  // Candidates: both planar (IPPE) solutions of every visible tag, each carried to the bundle
  // frame and refined on all corners at once (Levenberg–Marquardt).
  std::vector<Candidate> candidates;
  const cv::Mat no_distortion;
  for (const Detection& d : detections) {
    const BundleTag& tag = bundle_.tags[static_cast<std::size_t>(d.bundle_index)];
    const PlanarSolutions solutions = planar_solutions(tag, d, K);
    for (std::size_t s = 0; s < solutions.rvecs.size(); ++s) {
      const Isometry3 T_cam_ee = to_isometry(solutions.rvecs[s], solutions.tvecs[s]) * tag.T_ee_tag.inverse();
      cv::Mat rvec;
      cv::Mat tvec;
      to_rvec_tvec(T_cam_ee, rvec, tvec);
      cv::solvePnPRefineLM(object_ee, image_ideal, K, no_distortion, rvec, tvec);
      const Isometry3 refined = to_isometry(rvec, tvec);
      const bool duplicate = std::any_of(candidates.begin(), candidates.end(), [&](const Candidate& c) {
        return rotation_angle(c.T_cam_ee, refined) < core::deg_to_rad(1.0) &&
               (c.T_cam_ee.translation() - refined.translation()).norm() < 0.005;
      });
      if (!duplicate && refined.translation().z() > 0.0) {
        candidates.push_back({refined, rms_error(refined)});
      }
    }
  }
  if (candidates.empty()) {
    m.status = MeasurementStatus::kHighReprojection;
    return m;
  }
  std::sort(candidates.begin(), candidates.end(),
            [](const Candidate& a, const Candidate& b) { return a.error_px < b.error_px; });
  const double best_error = candidates.front().error_px;
  // A solution competes when it fits about as well as the best: within the factor, or within the
  // corners' own noise (a few tenths of a pixel), where a ratio of two tiny errors means nothing.
  const auto competitive = [&](const Candidate& c) {
    return c.error_px <= config_.ambiguity_factor * best_error + config_.ambiguity_slack_px;
  };
  // The other distinct solution, if any: the ambiguity is between rotations, not tiny refinements.
  const auto rival = std::find_if(candidates.begin() + 1, candidates.end(), [&](const Candidate& c) {
    return rotation_angle(c.T_cam_ee, candidates.front().T_cam_ee) > core::deg_to_rad(5.0);
  });
  m.ambiguity_ratio = rival != candidates.end() ? rival->error_px / std::max(best_error, 1e-9) : 0.0;

  const Candidate* chosen = &candidates.front();
  MeasurementStatus status = MeasurementStatus::kValid;
  if (reference) {
    // Among the solutions that fit, the one that agrees with the prediction.
    for (const Candidate& c : candidates) {
      if (competitive(c) && rotation_angle(c.T_cam_ee, *reference) < rotation_angle(chosen->T_cam_ee, *reference)) {
        chosen = &c;
      }
    }
    if (!prior && impl_->has_last) {
      const double dt = std::max(frame.t_capture - impl_->last_time, 1.0 / camera_.rate_hz);
      if (rotation_angle(chosen->T_cam_ee, impl_->last_pose) > config_.max_rotation_rate * dt) {
        status = MeasurementStatus::kRotationJump;
      }
    }
  } else if (rival != candidates.end() && competitive(*rival)) {
    status = MeasurementStatus::kAmbiguous;  // nothing to decide with: say so, never guess silently
  }
  if (status == MeasurementStatus::kValid && chosen->error_px > config_.max_reprojection_px) {
    status = MeasurementStatus::kHighReprojection;
  }

  m.status = status;
  m.T_cam_tag = chosen->T_cam_ee;
  m.reprojection_error_px = chosen->error_px;
  m.decision_margin = 1e9;
  m.tag_count = static_cast<int>(std::min<std::size_t>(detections.size(), PoseMeasurement::kMaxTags));
  for (int i = 0; i < m.tag_count; ++i) {
    const Detection& d = detections[static_cast<std::size_t>(i)];
    const BundleTag& tag = bundle_.tags[static_cast<std::size_t>(d.bundle_index)];
    core::TagObservation& o = m.tags[static_cast<std::size_t>(i)];
    o.id = d.id;
    o.corners = d.corners;
    o.T_cam_tag = chosen->T_cam_ee * tag.T_ee_tag;
    double sum = 0.0;
    for (std::size_t k = 0; k < 4; ++k) {
      sum += (camera_.project(o.T_cam_tag * tag.corners_tag()[k]) - d.corners[k]).squaredNorm();
    }
    o.reprojection_error_px = std::sqrt(sum / 4.0);
    o.decision_margin = decision_margin(gray, d.corners, *impl_->apriltag_family, config_.sharpening);
    m.decision_margin = std::min(m.decision_margin, o.decision_margin);
  }
  if (m.valid()) {
    impl_->has_last = true;
    impl_->last_pose = m.T_cam_tag;
    impl_->last_time = frame.t_capture;
  }
  return m;
}

std::vector<core::TagObservation> TagTracker::detect_all(const Frame& frame, double tag_size) {
  const std::string problem = frame.image.problem();
  if (!problem.empty()) {
    throw InputError("frame " + std::to_string(frame.sequence) + ": " + problem);
  }
  if (frame.image.width != camera_.width || frame.image.height != camera_.height) {
    throw InputError("frame " + std::to_string(frame.sequence) + " is " + std::to_string(frame.image.width) + "×" +
                     std::to_string(frame.image.height) + ", the intrinsics are for " + std::to_string(camera_.width) +
                     "×" + std::to_string(camera_.height));
  }
  if (!(tag_size > 0.0)) {
    throw InputError("tag size must be positive");
  }
  const cv::Mat gray = gray_of(frame.image);
  const std::vector<Detection> detections =
      impl_->detect_in(gray, cv::Rect(0, 0, camera_.width, camera_.height), config_.decimate, bundle_, false, camera_);
  const cv::Mat K = (cv::Mat_<double>(3, 3) << camera_.fx, 0, camera_.cx, 0, camera_.fy, camera_.cy, 0, 0, 1);
  std::vector<core::TagObservation> out;
  for (const Detection& d : detections) {
    BundleTag tag;
    tag.id = d.id;
    tag.size = d.bundle_index >= 0 ? bundle_.tags[static_cast<std::size_t>(d.bundle_index)].size : tag_size;
    PlanarSolutions solutions = planar_solutions(tag, d, K);
    if (solutions.rvecs.empty()) {
      continue;  // a degenerate quad
    }
    core::TagObservation o;
    o.id = d.id;
    o.corners = d.corners;
    o.reprojection_error_px = 1e9;
    for (std::size_t i = 0; i < solutions.rvecs.size(); ++i) {
      cv::solvePnPRefineLM(solutions.object, solutions.image, K, cv::Mat(), solutions.rvecs[i], solutions.tvecs[i]);
      const Isometry3 T = to_isometry(solutions.rvecs[i], solutions.tvecs[i]);
      double sum = 0.0;
      for (std::size_t k = 0; k < 4; ++k) {
        sum += (camera_.project(T * tag.corners_tag()[k]) - d.corners[k]).squaredNorm();
      }
      const double error = std::sqrt(sum / 4.0);
      if (error < o.reprojection_error_px) {
        o.reprojection_error_px = error;
        o.T_cam_tag = T;
      }
    }
    o.decision_margin = decision_margin(gray, d.corners, *impl_->apriltag_family, config_.sharpening);
    out.push_back(o);
  }
  return out;
}

}  // namespace exoservo::vision
