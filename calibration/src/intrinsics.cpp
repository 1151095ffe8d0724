#include "exoservo/core/statistics.hpp"
#include "exoservo/calibration/intrinsics.hpp"

#include <ceres/ceres.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/calib3d.hpp>

#include "exoservo/core/error.hpp"
#include "pose_vector.hpp"
#include "lens_projection.hpp"

namespace exoservo::calibration {
namespace {

using Pose6 = std::array<double, 6>;  // angle-axis, translation
constexpr int kLensParams = 10;        // fx fy cx cy k1 k2 p1 p2 k3 k4 (kIntrinsicNames)
using LensParams = std::array<double, kLensParams>;

// The coefficients a model does not use, held at zero.
std::vector<int> held_by(DistortionModel model) {
  switch (model) {
    case DistortionModel::kPinholeRadtan:
      return {8, 9};
    case DistortionModel::kPinholeRadtanK3:
      return {9};
    case DistortionModel::kFisheye:
      return {6, 7};
  }
  return {};
}

// Below this largest tilt the views are treated as face-on (docs/calibration.md asks for 20–45°).
constexpr double kMinTiltDeg = 10.0;
// Below this largest angle between two views' targets, the views are treated as parallel.
constexpr double kMinSpreadDeg = 10.0;
// Below this share of the image's coverage cells reached, distortion is learnt from too little.
constexpr double kMinCoverage = 0.6;

// Starting values: the focal length and principal point from the views' homographies
// (cv::initCameraMatrix2D, Zhang's closed form with square pixels), each view's pose by PnP
// without distortion.
void initial_guess(const std::vector<const ViewDetections*>& views, int width, int height,
                   LensParams& intrinsics, std::vector<Pose6>& poses) {
  std::vector<std::vector<cv::Point3f>> object(views.size());
  std::vector<std::vector<cv::Point2f>> image(views.size());
  for (std::size_t i = 0; i < views.size(); ++i) {
    for (std::size_t k = 0; k < views[i]->pixels.size(); ++k) {
      const core::Vector3& X = views[i]->points[k];
      object[i].emplace_back(static_cast<float>(X.x()), static_cast<float>(X.y()), static_cast<float>(X.z()));
      image[i].emplace_back(static_cast<float>(views[i]->pixels[k].x()), static_cast<float>(views[i]->pixels[k].y()));
    }
  }
  const cv::Mat K = cv::initCameraMatrix2D(object, image, cv::Size(width, height), 1.0);
  intrinsics = {K.at<double>(0, 0), K.at<double>(1, 1), K.at<double>(0, 2), K.at<double>(1, 2), 0, 0, 0, 0, 0, 0};
  poses.resize(views.size());
  for (std::size_t i = 0; i < views.size(); ++i) {
    cv::Mat rvec;
    cv::Mat tvec;
    cv::solvePnP(object[i], image[i], K, cv::noArray(), rvec, tvec);
    for (int j = 0; j < 3; ++j) {
      poses[i][static_cast<std::size_t>(j)] = rvec.at<double>(j);
      poses[i][static_cast<std::size_t>(j) + 3] = tvec.at<double>(j);
    }
  }
}

struct Solve {
  LensParams intrinsics{};
  bool fisheye = false;
  std::vector<Pose6> poses;
  int iterations = 0;
};

// Least squares over every used view's points: the intrinsics shared, one pose per view.
// Plain squared error (no robust loss): outliers are whole views, removed by the caller, and the
// covariance below is then the textbook one.
void solve(const std::vector<const ViewDetections*>& views, DistortionModel model, Solve& s,
           std::array<double, kLensParams>* sigma) {
  ceres::Problem::Options problem_options;
  problem_options.manifold_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  int residuals = 0;
  for (std::size_t i = 0; i < views.size(); ++i) {
    for (std::size_t k = 0; k < views[i]->pixels.size(); ++k) {
      const core::Vector3& X = views[i]->points[k];
      auto* cost = new ceres::AutoDiffCostFunction<ReprojectionResidual, 2, kLensParams, 6>(new ReprojectionResidual{
          {X.x(), X.y(), X.z()}, views[i]->pixels[k].x(), views[i]->pixels[k].y(), s.fisheye});
      problem.AddResidualBlock(cost, nullptr, s.intrinsics.data(), s.poses[i].data());
      residuals += 2;
    }
  }
  const std::vector<int> held = held_by(model);
  problem.SetManifold(s.intrinsics.data(), new ceres::SubsetManifold(kLensParams, held));
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_SCHUR;  // the lens's parameters shared, 6 per view
  options.max_num_iterations = 200;
  options.function_tolerance = 1e-12;
  options.parameter_tolerance = 1e-12;
  options.gradient_tolerance = 1e-12;
  options.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  s.iterations += static_cast<int>(summary.iterations.size());
  if (!summary.IsSolutionUsable()) {
    throw InputError("intrinsics: the solver failed: " + summary.message);
  }
  if (sigma == nullptr) {
    return;
  }
  // Covariance = (JᵀJ)⁻¹ scaled by the residuals' variance, Σr² / (residuals − free parameters),
  // from the Jacobian at the solution (Evaluate gives it in the held coefficients' tangent space:
  // the lens's free parameters first, then 6 per view). Formed here rather than by
  // ceres::Covariance, whose dense SVD frees Eigen temporaries across the library's boundary in a
  // way the address sanitizer reports (an aligned allocation freed as a plain one).
  ceres::CRSMatrix crs;
  problem.Evaluate(ceres::Problem::EvaluateOptions(), nullptr, nullptr, nullptr, &crs);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int r = 0; r < crs.num_rows; ++r) {
    for (int k = crs.rows[static_cast<std::size_t>(r)]; k < crs.rows[static_cast<std::size_t>(r) + 1]; ++k) {
      J(r, crs.cols[static_cast<std::size_t>(k)]) = crs.values[static_cast<std::size_t>(k)];
    }
  }
  // Rank, on unit-norm columns (focal lengths in hundreds of px, k3 near 1 would hide it).
  const Eigen::VectorXd norms = J.colwise().norm().transpose().cwiseMax(1e-300);
  const Eigen::MatrixXd Js = J * norms.cwiseInverse().asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(Js.transpose() * Js);
  if (!(eig.eigenvalues()[0] > 1e-14 * eig.eigenvalues()[eig.eigenvalues().size() - 1])) {
    throw InputError(
        "intrinsics: the views cannot determine every parameter (the information matrix is singular): "
        "show the target at more distances and tilts, and in the image's corners");
  }
  const Eigen::MatrixXd H_inv = (J.transpose() * J).ldlt().solve(Eigen::MatrixXd::Identity(J.cols(), J.cols()));
  const int free_parameters = kLensParams - static_cast<int>(held.size()) + 6 * static_cast<int>(views.size());
  const double variance = 2.0 * summary.final_cost / std::max(1, residuals - free_parameters);
  sigma->fill(0.0);
  Eigen::Index column = 0;
  for (int j = 0; j < kLensParams; ++j) {
    if (std::find(held.begin(), held.end(), j) != held.end()) {
      continue;
    }
    (*sigma)[static_cast<std::size_t>(j)] = std::sqrt(std::max(0.0, H_inv(column, column) * variance));
    ++column;
  }
}

// Residuals (detected − projected) and RMS of one view under the solution.
void residuals_of(const ViewDetections& view, const LensParams& intrinsics, bool fisheye, const Pose6& pose,
                  ViewFit& fit) {
  fit.residuals.clear();
  double sq = 0.0;
  for (std::size_t k = 0; k < view.pixels.size(); ++k) {
    const double X[3] = {view.points[k].x(), view.points[k].y(), view.points[k].z()};
    double uv[2];
    project_lens(intrinsics.data(), pose.data(), X, fisheye, uv);
    const core::Vector2 r(view.pixels[k].x() - uv[0], view.pixels[k].y() - uv[1]);
    fit.residuals.push_back(r);
    sq += r.squaredNorm();
  }
  fit.rms_px = view.pixels.empty() ? 0.0 : std::sqrt(sq / static_cast<double>(view.pixels.size()));
}

}  // namespace

IntrinsicsResult calibrate_intrinsics(const std::vector<ViewDetections>& views, int width, int height,
                                      const IntrinsicsOptions& options) {
  IntrinsicsResult result;
  result.model = options.model;
  std::vector<std::size_t> used;
  std::string empty_views;
  for (std::size_t i = 0; i < views.size(); ++i) {
    ViewFit fit;
    fit.name = views[i].name;
    fit.pixels = views[i].pixels;
    if (views[i].pixels.size() != views[i].points.size()) {
      throw InputError("intrinsics: " + views[i].name + ": " + std::to_string(views[i].pixels.size()) +
                       " pixels for " + std::to_string(views[i].points.size()) + " target points");
    }
    if (views[i].pixels.size() < 4) {
      fit.used = false;
      fit.rejected = "target not found";
      empty_views += (empty_views.empty() ? "" : ", ") + views[i].name;
    } else {
      used.push_back(i);
    }
    result.views.push_back(fit);
  }
  const int needed = std::max(3, options.min_views);
  if (static_cast<int>(used.size()) < needed) {
    throw InputError("intrinsics: the target was found in " + std::to_string(used.size()) + " of " +
                     std::to_string(views.size()) + " views; at least " + std::to_string(needed) +
                     " are needed to determine the focal length, principal point and distortion" +
                     (empty_views.empty() ? std::string() : " (not found in: " + empty_views + ")"));
  }

  std::vector<const ViewDetections*> active;
  for (std::size_t i : used) {
    active.push_back(&views[i]);
  }
  Solve s;
  s.fisheye = options.model == DistortionModel::kFisheye;
  initial_guess(active, width, height, s.intrinsics, s.poses);
  // Solve; reject the worst view while it stands out (its RMS above outlier_factor × the median
  // and above the floor), one at a time, re-solving from the last solution.
  for (;;) {
    solve(active, options.model, s, nullptr);
    std::vector<double> rms;
    for (std::size_t a = 0; a < active.size(); ++a) {
      ViewFit& fit = result.views[used[a]];
      residuals_of(*active[a], s.intrinsics, s.fisheye, s.poses[a], fit);
      rms.push_back(fit.rms_px);
    }
    const double med = core::median(rms);
    const std::size_t worst = static_cast<std::size_t>(std::max_element(rms.begin(), rms.end()) - rms.begin());
    const double limit = std::max(options.outlier_factor * med, options.outlier_floor_px);
    if (rms[worst] <= limit || static_cast<int>(active.size()) <= needed) {
      break;
    }
    ViewFit& fit = result.views[used[worst]];
    fit.used = false;
    fit.rejected = "outlier: RMS " + format_number(rms[worst], 3) + " px against a median of " + format_number(med, 3) +
                   " px";
    active.erase(active.begin() + static_cast<std::ptrdiff_t>(worst));
    s.poses.erase(s.poses.begin() + static_cast<std::ptrdiff_t>(worst));
    used.erase(used.begin() + static_cast<std::ptrdiff_t>(worst));
  }
  // A face-on set of views cannot separate the focal length from the distance: said as such,
  // before the covariance says only that it is singular.
  double tilt_max = 0.0;
  for (const Pose6& pose : s.poses) {
    tilt_max = std::max(tilt_max, core::rad_to_deg(std::acos(std::min(1.0, std::abs(pose_of(pose.data()).linear()(2, 2))))));
  }
  if (tilt_max < kMinTiltDeg) {
    throw InputError("intrinsics: every view sees the target nearly face-on (tilt at most " + format_number(tilt_max, 1) +
                     "°): the focal length cannot be told from the distance; tilt the target 20–45° in some views");
  }
  // Views whose targets are all parallel (one orientation, moved about) give Zhang's method one
  // constraint on the focal length instead of one per view: as undetermined as face-on.
  double spread = 0.0;
  for (std::size_t a = 0; a < s.poses.size(); ++a) {
    for (std::size_t b = a + 1; b < s.poses.size(); ++b) {
      const core::Vector3 na = pose_of(s.poses[a].data()).linear().col(2);
      const core::Vector3 nb = pose_of(s.poses[b].data()).linear().col(2);
      spread = std::max(spread, std::acos(std::clamp(na.dot(nb), -1.0, 1.0)));
    }
  }
  if (core::rad_to_deg(spread) < kMinSpreadDeg) {
    throw InputError("intrinsics: the target is parallel in every view (its orientation differs by at most " +
                     format_number(core::rad_to_deg(spread), 1) +
                     "°): the focal length cannot be determined; turn the target to different sides between views");
  }
  solve(active, options.model, s, &result.sigma);  // converged already: this adds the covariance

  vision::CameraModel& c = result.camera;
  c.width = width;
  c.height = height;
  c.fx = s.intrinsics[0];
  c.fy = s.intrinsics[1];
  c.cx = s.intrinsics[2];
  c.cy = s.intrinsics[3];
  c.k1 = s.intrinsics[4];
  c.k2 = s.intrinsics[5];
  c.p1 = s.intrinsics[6];
  c.p2 = s.intrinsics[7];
  c.k3 = s.intrinsics[8];
  c.k4 = s.intrinsics[9];
  c.lens = s.fisheye ? vision::Lens::kFisheye : vision::Lens::kRadialTangential;
  result.solver_iterations = s.iterations;
  result.coverage.assign(static_cast<std::size_t>(result.coverage_cols * result.coverage_rows), 0);
  double sq = 0.0;
  result.tilt_min_deg = 180.0;
  result.tilt_max_deg = 0.0;
  for (std::size_t a = 0; a < active.size(); ++a) {
    ViewFit& fit = result.views[used[a]];
    residuals_of(*active[a], s.intrinsics, s.fisheye, s.poses[a], fit);
    fit.T_cam_target = pose_of(s.poses[a].data());
    fit.tilt_deg = core::rad_to_deg(std::acos(std::min(1.0, std::abs(fit.T_cam_target.linear()(2, 2)))));
    result.tilt_min_deg = std::min(result.tilt_min_deg, fit.tilt_deg);
    result.tilt_max_deg = std::max(result.tilt_max_deg, fit.tilt_deg);
    for (std::size_t k = 0; k < fit.residuals.size(); ++k) {
      sq += fit.residuals[k].squaredNorm();
      const int gx = std::clamp(static_cast<int>(fit.pixels[k].x() / width * result.coverage_cols), 0,
                                result.coverage_cols - 1);
      const int gy = std::clamp(static_cast<int>(fit.pixels[k].y() / height * result.coverage_rows), 0,
                                result.coverage_rows - 1);
      ++result.coverage[static_cast<std::size_t>(gy * result.coverage_cols + gx)];
    }
    result.points += static_cast<int>(fit.residuals.size());
  }
  result.used_views = static_cast<int>(active.size());
  result.rms_px = std::sqrt(sq / std::max(1, result.points));
  result.coverage_fraction =
      static_cast<double>(std::count_if(result.coverage.begin(), result.coverage.end(), [](int n) { return n > 0; })) /
      static_cast<double>(result.coverage.size());
  // What docs/calibration.md calls acceptable, said where it is not.
  if (result.coverage_fraction < kMinCoverage) {
    result.warnings.push_back("the target reached " + format_number(100.0 * result.coverage_fraction, 0) +
                              " % of the image's cells: distortion is extrapolated beyond them; add views near the "
                              "image's edges and corners");
  }
  if (result.rms_px > 0.3) {
    result.warnings.push_back("reprojection RMS " + format_number(result.rms_px, 3) +
                              " px (over 0.3 px): a bent target, motion blur or a lens the model does not fit");
  }
  return result;
}

}  // namespace exoservo::calibration
