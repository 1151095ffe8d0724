#include "exoservo/calibration/extrinsics.hpp"

#include <ceres/ceres.h>

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <opencv2/calib3d.hpp>
#include <set>

#include "exoservo/core/error.hpp"
#include "eye_to_hand.hpp"

namespace exoservo::calibration {
namespace {

struct Problem {
  std::vector<TagResidual> tags;
  std::vector<std::size_t> frame_of;  // per tag residual
};

Problem build(const Setup& setup, const vision::TagBundle& bundle, const std::vector<ExtrinsicsFrame>& frames,
              const std::vector<bool>& use_frame) {
  Problem p;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    if (!use_frame[f]) {
      continue;
    }
    for (const SeenTag& seen : frames[f].tags) {
      const int index = bundle.find(seen.id);
      if (index < 0) {
        continue;
      }
      const vision::BundleTag& tag = bundle.tags[static_cast<std::size_t>(index)];
      p.tags.push_back({&setup, frames[f].q, tag.T_ee_tag, tag.corners_tag(), seen.corners});
      p.frame_of.push_back(f);
    }
  }
  return p;
}

// The parameters not held, in order.
std::vector<int> free_columns(const std::vector<int>& held) {
  std::vector<int> free;
  for (int c = 0; c < kParams; ++c) {
    if (std::find(held.begin(), held.end(), c) == held.end()) {
      free.push_back(c);
    }
  }
  return free;
}

// Solves x over the problem's tags with the held parameters fixed; optionally the Jacobian there.
// The Huber loss applies to each tag's 8 residuals together (one block per tag and frame: one
// forward-kinematics pass serves its four corners).
void solve(const Problem& prob, const std::vector<int>& held, double huber_px, Params& x, Eigen::MatrixXd* jacobian) {
  ceres::Problem::Options problem_options;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  ceres::HuberLoss loss(huber_px);
  for (const TagResidual& t : prob.tags) {
    problem.AddResidualBlock(new ceres::NumericDiffCostFunction<TagResidual, ceres::CENTRAL, 8, kParams>(
                                 new TagResidual(t)),
                             &loss, x.data());
  }
  if (!held.empty()) {
    problem.SetManifold(x.data(), new ceres::SubsetManifold(kParams, held));
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = 100;
  options.function_tolerance = 1e-10;
  options.parameter_tolerance = 1e-10;
  options.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  if (!summary.IsSolutionUsable()) {
    throw InputError("extrinsics: the solver failed: " + summary.message);
  }
  if (jacobian != nullptr) {
    ceres::Problem::EvaluateOptions plain;  // without the loss
    plain.apply_loss_function = false;
    ceres::CRSMatrix crs;
    problem.Evaluate(plain, nullptr, nullptr, nullptr, &crs);
    // The Jacobian in the full 21 coordinates (Evaluate gives it in the manifold's tangent space
    // when parameters are held: those columns are then absent; put them back as zeros).
    jacobian->setZero(crs.num_rows, kParams);
    const std::vector<int> free = free_columns(held);
    for (int r = 0; r < crs.num_rows; ++r) {
      for (int k = crs.rows[static_cast<std::size_t>(r)]; k < crs.rows[static_cast<std::size_t>(r) + 1]; ++k) {
        const int c = crs.cols[static_cast<std::size_t>(k)];
        const int column = crs.num_cols == kParams ? c : free[static_cast<std::size_t>(c)];
        (*jacobian)(r, column) = crs.values[static_cast<std::size_t>(k)];
      }
    }
  }
}

// One pose per dwell: PnP on every corner of the dwell's first frame that sees the bundle.
bool bundle_pose(const ExtrinsicsFrame& frame, const vision::TagBundle& bundle, const vision::CameraModel& camera,
                 Isometry3& T_cam_bundle) {
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  for (const SeenTag& seen : frame.tags) {
    const int index = bundle.find(seen.id);
    if (index < 0) {
      continue;
    }
    const vision::BundleTag& tag = bundle.tags[static_cast<std::size_t>(index)];
    const auto corners = tag.corners_tag();
    for (int k = 0; k < 4; ++k) {
      const Vector3 p = tag.T_ee_tag * corners[static_cast<std::size_t>(k)];
      object.emplace_back(p.x(), p.y(), p.z());
      // Undistorted by the camera model (either lens), so PnP needs K alone.
      const core::Vector2 ideal = camera.undistort_pixel(seen.corners[static_cast<std::size_t>(k)]);
      image.emplace_back(ideal.x(), ideal.y());
    }
  }
  if (object.size() < 4) {
    return false;
  }
  const cv::Mat K = (cv::Mat_<double>(3, 3) << camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1);
  cv::Mat rvec;
  cv::Mat tvec;
  if (!cv::solvePnP(object, image, K, cv::noArray(), rvec, tvec, false,
                    object.size() == 4 ? cv::SOLVEPNP_IPPE : cv::SOLVEPNP_ITERATIVE)) {
    return false;
  }
  cv::Mat R;
  cv::Rodrigues(rvec, R);
  T_cam_bundle = Isometry3::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      T_cam_bundle.linear()(r, c) = R.at<double>(r, c);
    }
    T_cam_bundle.translation()[r] = tvec.at<double>(r);
  }
  return true;
}

// The rotations between dwells must span two axes for the hand-eye problem to have one solution
// (Tsai & Lenz): say which way the motion falls short.
void check_motion(const std::vector<Isometry3>& base_tool_poses) {
  double largest = 0.0;
  std::vector<Vector3> axes;
  for (std::size_t i = 1; i < base_tool_poses.size(); ++i) {
    const Eigen::AngleAxisd rel(base_tool_poses[0].linear().transpose() * base_tool_poses[i].linear());
    largest = std::max(largest, std::abs(rel.angle()));
    if (std::abs(rel.angle()) > core::deg_to_rad(5.0)) {
      axes.push_back(base_tool_poses[0].linear() * rel.axis());
    }
  }
  if (largest < core::deg_to_rad(5.0)) {
    throw InputError("extrinsics: the dwells differ by pure translation (the tool's orientation changes by at most " +
                     format_number(core::rad_to_deg(largest), 1) +
                     "°): the camera's and the cuff's rotations cannot be told apart; plan dwells that turn the hand");
  }
  double spread = 0.0;
  for (std::size_t i = 0; i < axes.size(); ++i) {
    for (std::size_t j = i + 1; j < axes.size(); ++j) {
      spread = std::max(spread, std::acos(std::min(1.0, std::abs(axes[i].dot(axes[j])))));
    }
  }
  if (spread < core::deg_to_rad(10.0)) {
    throw InputError("extrinsics: every dwell turns the tool about one axis (one joint moving?): the rotation about "
                     "that axis and the translation along it cannot be determined; plan dwells that move several joints");
  }
}

const char* parameter_name(int i) {
  static const char* names[kParams] = {
      "T_cam_base.rx", "T_cam_base.ry", "T_cam_base.rz", "T_cam_base.tx", "T_cam_base.ty", "T_cam_base.tz",
      "T_tool_bundle.rx", "T_tool_bundle.ry", "T_tool_bundle.rz", "T_tool_bundle.tx", "T_tool_bundle.ty",
      "T_tool_bundle.tz", "d_e", "d_w", "joint 1 offset", "joint 2 offset", "joint 3 offset", "joint 4 offset",
      "joint 5 offset", "joint 6 offset", "joint 7 offset"};
  return names[i];
}

bool is_length(int i) { return (i >= 3 && i < 6) || (i >= 9 && i < 12) || i == kDe || i == kDw; }

// Standard deviations that count dwells, not frames, as the independent samples: the frames of a
// dwell share its encoder reading (quantised to 0.04° on the shoulder) and the intrinsics' error
// at that pose, so their corners' errors are not independent, and the textbook (JᵀJ)⁻¹s² is several
// times too small. Two estimates, the larger kept: the cluster-robust ("sandwich") covariance
// H⁻¹ (Σ_d g_d g_dᵀ) H⁻¹ · G/(G−1), g_d = J_dᵀ r_d, which needs many more dwells G than parameters
// and reads low when they are few; and the textbook one inflated by the frames per dwell (the
// design effect of wholly correlated frames), an upper bound when they are not.
std::array<double, kParams> dwell_robust_sigma(const Problem& prob, const std::vector<int>& dwell_of_block,
                                               const std::vector<int>& held, const Params& x, const Eigen::MatrixXd& J) {
  const std::vector<int> free = free_columns(held);
  const Eigen::Index n = static_cast<Eigen::Index>(free.size());
  Eigen::MatrixXd A(J.rows(), n);
  for (Eigen::Index k = 0; k < n; ++k) {
    A.col(k) = J.col(free[static_cast<std::size_t>(k)]);
  }
  std::map<int, Eigen::VectorXd> gradient;  // per dwell
  double sum_sq = 0.0;
  for (std::size_t b = 0; b < prob.tags.size(); ++b) {
    double r[8];
    prob.tags[b](x.data(), r);  // as Evaluate computed J: every block evaluated there
    const Eigen::Map<const Eigen::Matrix<double, 8, 1>> residual(r);
    sum_sq += residual.squaredNorm();
    Eigen::VectorXd& g = gradient.try_emplace(dwell_of_block[b], Eigen::VectorXd::Zero(n)).first->second;
    g += A.middleRows(static_cast<Eigen::Index>(8 * b), 8).transpose() * residual;
  }
  const Eigen::MatrixXd H_inv = (A.transpose() * A).ldlt().solve(Eigen::MatrixXd::Identity(n, n));
  Eigen::MatrixXd meat = Eigen::MatrixXd::Zero(n, n);
  for (const auto& [dwell, g] : gradient) {
    meat += g * g.transpose();
  }
  const double groups = static_cast<double>(gradient.size());
  const Eigen::MatrixXd clustered = H_inv * meat * H_inv * (groups / std::max(1.0, groups - 1.0));
  const double variance = sum_sq / std::max(1.0, static_cast<double>(A.rows() - n));
  const double frames_per_dwell = static_cast<double>(std::set<std::size_t>(prob.frame_of.begin(), prob.frame_of.end()).size()) / groups;
  std::array<double, kParams> sigma{};
  for (Eigen::Index k = 0; k < n; ++k) {
    const double textbook = H_inv(k, k) * variance * frames_per_dwell;
    sigma[static_cast<std::size_t>(free[static_cast<std::size_t>(k)])] = std::sqrt(std::max({0.0, clustered(k, k), textbook}));
  }
  return sigma;
}

}  // namespace

ExtrinsicsResult calibrate_extrinsics(const kinematics::RobotModel& nominal, const vision::CameraModel& camera,
                                      const vision::TagBundle& bundle, const std::vector<ExtrinsicsFrame>& frames,
                                      const ExtrinsicsOptions& options) {
  Setup setup;
  setup.nominal = &nominal;
  setup.camera = &camera;
  setup.lengths = kinematics::chain_lengths(nominal);

  // One PnP pose and one nominal tool pose per dwell.
  std::map<int, std::pair<std::size_t, Isometry3>> first_frame;  // dwell → its first frame and PnP pose
  for (std::size_t f = 0; f < frames.size(); ++f) {
    if (!frames[f].q.allFinite()) {
      throw InputError("extrinsics: " + frames[f].name + ": joint angles are not finite");
    }
    Isometry3 T_cam_bundle;
    if (first_frame.count(frames[f].dwell) == 0 && bundle_pose(frames[f], bundle, camera, T_cam_bundle)) {
      first_frame[frames[f].dwell] = {f, T_cam_bundle};
    }
  }
  if (first_frame.size() < 4) {
    throw InputError("extrinsics: the bundle was seen in " + std::to_string(first_frame.size()) +
                     " dwells; at least 4 dwells at different orientations are needed");
  }
  std::vector<cv::Mat> R_world2cam, t_world2cam, R_base2gripper, t_base2gripper;
  std::vector<Isometry3> tool_poses;
  const Params zero{};
  for (const auto& [dwell, first] : first_frame) {
    const auto& [f, T_cam_bundle] = first;
    const Isometry3 T_base_tool = base_tool(setup, zero.data(), frames[f].q);
    tool_poses.push_back(T_base_tool);
    // OpenCV's A X = Z B with A = T_cam_bundle ("world" = the bundle), B = T_base_tool (its
    // "base" = our tool, its "gripper" = our base): X = T_bundle_tool, Z = T_cam_base.
    const auto mat = [](const Eigen::Matrix3d& R) {
      return cv::Mat((cv::Mat_<double>(3, 3) << R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)));
    };
    const auto vec = [](const Vector3& t) { return cv::Mat((cv::Mat_<double>(3, 1) << t.x(), t.y(), t.z())); };
    R_world2cam.push_back(mat(T_cam_bundle.linear()));
    t_world2cam.push_back(vec(T_cam_bundle.translation()));
    R_base2gripper.push_back(mat(T_base_tool.linear()));
    t_base2gripper.push_back(vec(T_base_tool.translation()));
  }
  check_motion(tool_poses);
  cv::Mat R_x, t_x, R_z, t_z;
  cv::calibrateRobotWorldHandEye(R_world2cam, t_world2cam, R_base2gripper, t_base2gripper, R_x, t_x, R_z, t_z);
  const auto iso = [](const cv::Mat& R, const cv::Mat& t) {
    Isometry3 T = Isometry3::Identity();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        T.linear()(r, c) = R.at<double>(r, c);
      }
      T.translation()[r] = t.at<double>(r);
    }
    return T;
  };
  Params x{};
  set_pose(iso(R_z, t_z), x.data() + kCamera);
  set_pose(iso(R_x, t_x).inverse(), x.data() + kBundle);

  // Extrinsics first (the kinematics held), then identifiability on the full set.
  std::vector<int> held;
  for (int i = kDe; i < kParams; ++i) {
    held.push_back(i);
  }
  std::vector<bool> all(frames.size(), true);
  const Problem everything = build(setup, bundle, frames, all);
  ExtrinsicsResult result;
  solve(everything, held, options.huber_px, x, nullptr);
  if (options.kinematics) {
    held.clear();
  }
  // Identifiability: the column-scaled Jacobian's weakest directions. Each is blamed on the
  // kinematic parameter (else the extrinsic one) that dominates it, which is then held.
  Eigen::MatrixXd J;
  for (;;) {
    solve(everything, held, options.huber_px, x, &J);
    const std::vector<int> free = free_columns(held);
    Eigen::MatrixXd Js(J.rows(), static_cast<Eigen::Index>(free.size()));
    for (std::size_t k = 0; k < free.size(); ++k) {
      const double norm = J.col(free[k]).norm();
      Js.col(static_cast<Eigen::Index>(k)) = norm > 0 ? Eigen::VectorXd(J.col(free[k]) / norm) : Eigen::VectorXd(J.col(free[k]));
    }
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Js, Eigen::ComputeThinV);
    const Eigen::VectorXd s = svd.singularValues();
    result.singular_values.assign(s.data(), s.data() + s.size());
    const Eigen::Index weakest = s.size() - 1;
    if (s[weakest] > options.identifiability_tolerance * s[0]) {
      break;
    }
    const Eigen::VectorXd v = svd.matrixV().col(weakest);
    int blame = -1;
    double best = 0.0;
    for (std::size_t k = 0; k < free.size(); ++k) {
      const double weight = std::abs(v[static_cast<Eigen::Index>(k)]);
      const bool kinematic = free[k] >= kDe;
      if (kinematic && weight > best) {
        best = weight;
        blame = free[k];
      }
    }
    if (blame < 0 || best < 0.1) {
      throw InputError("extrinsics: the motion cannot determine " + std::string(parameter_name(free[static_cast<std::size_t>(
                           std::max_element(v.data(), v.data() + v.size(), [](double a, double b) { return std::abs(a) < std::abs(b); }) -
                           v.data())])) +
                       " (the information matrix is singular there): plan dwells that move every joint and turn the hand");
    }
    held.push_back(blame);
    std::sort(held.begin(), held.end());
    x[static_cast<std::size_t>(blame)] = 0.0;
    result.warnings.push_back(std::string(parameter_name(blame)) +
                              ": not determined by these dwells (its effect is the same as other parameters'); held at "
                              "its nominal value");
  }

  // Hold-out: every fifth dwell left out of a fit of the others, then its residuals.
  std::vector<int> dwells;
  for (const auto& entry : first_frame) {
    dwells.push_back(entry.first);
  }
  std::set<int> held_out;
  const int stride = static_cast<int>(std::lround(1.0 / std::clamp(options.holdout_fraction, 0.05, 0.5)));
  for (std::size_t i = 0; i < dwells.size(); ++i) {
    if (static_cast<int>(i) % stride == stride - 1) {
      held_out.insert(dwells[i]);
    }
  }
  if (!held_out.empty() && dwells.size() - held_out.size() >= 4) {
    std::vector<bool> fit_frames(frames.size());
    std::vector<bool> test_frames(frames.size());
    for (std::size_t f = 0; f < frames.size(); ++f) {
      test_frames[f] = held_out.count(frames[f].dwell) > 0;
      fit_frames[f] = !test_frames[f];
    }
    Params x_fit = x;
    solve(build(setup, bundle, frames, fit_frames), held, options.huber_px, x_fit, nullptr);
    const Problem test = build(setup, bundle, frames, test_frames);
    double sq = 0.0;
    int n = 0;
    for (const TagResidual& t : test.tags) {
      double r[8];
      if (t(x_fit.data(), r)) {
        for (double v : r) {
          sq += v * v;
        }
        n += 4;
      }
    }
    result.holdout_rms_px = n > 0 ? std::sqrt(sq / n) : 0.0;
    result.holdout_dwells = static_cast<int>(held_out.size());
  }

  Eigen::MatrixXd J_final;
  solve(everything, held, options.huber_px, x, &J_final);
  std::vector<int> dwell_of_block;
  for (std::size_t f : everything.frame_of) {
    dwell_of_block.push_back(frames[f].dwell);
  }
  const std::array<double, kParams> sigma = dwell_robust_sigma(everything, dwell_of_block, held, x, J_final);
  result.T_cam_base = pose_of(x.data() + kCamera);
  result.T_tool_bundle = pose_of(x.data() + kBundle);
  result.d_e_correction = x[kDe];
  result.d_w_correction = x[kDw];
  for (int j = 0; j < core::kDof; ++j) {
    result.joint_offsets[j] = x[static_cast<std::size_t>(kOffset0 + j)];
  }
  for (int i = 0; i < kParams; ++i) {
    if (!options.kinematics && i >= kDe) {
      break;
    }
    EstimatedParameter p;
    p.name = parameter_name(i);
    p.unit = is_length(i) ? "m" : "rad";
    // d_e and d_w as lengths (nominal + correction); the poses' coordinates and the joint
    // offsets as they are (nominal 0).
    p.nominal = i == kDe ? setup.lengths.d[kinematics::kUpperArmJoint - 1]
                : i == kDw ? setup.lengths.d[kinematics::kForearmJoint - 1]
                           : 0.0;
    p.value = (i == kDe || i == kDw ? p.nominal : 0.0) + x[static_cast<std::size_t>(i)];
    p.sigma = sigma[static_cast<std::size_t>(i)];
    p.determined = std::find(held.begin(), held.end(), i) == held.end();
    result.parameters.push_back(p);
  }
  // Residuals per frame, without the robust loss.
  result.frame_rms_px.assign(frames.size(), 0.0);
  std::vector<int> frame_points(frames.size(), 0);
  double sq = 0.0;
  for (std::size_t k = 0; k < everything.tags.size(); ++k) {
    double r[8];
    if (!everything.tags[k](x.data(), r)) {
      continue;
    }
    for (double v : r) {
      result.frame_rms_px[everything.frame_of[k]] += v * v;
      sq += v * v;
    }
    frame_points[everything.frame_of[k]] += 4;
    result.corners += 4;
  }
  for (std::size_t f = 0; f < frames.size(); ++f) {
    result.frame_rms_px[f] = frame_points[f] > 0 ? std::sqrt(result.frame_rms_px[f] / frame_points[f]) : 0.0;
  }
  result.rms_px = std::sqrt(sq / std::max(1, result.corners));
  result.frames = static_cast<int>(frames.size());
  result.dwells = static_cast<int>(dwells.size());
  // What docs/calibration.md calls acceptable, said where it is not.
  const int free_parameters = kParams - static_cast<int>(held.size());
  if (result.dwells <= free_parameters) {
    result.warnings.push_back(std::to_string(result.dwells) + " dwells for " + std::to_string(free_parameters) +
                              " parameters: too few to estimate the dwells' shared errors, the standard deviations "
                              "are the frames-per-dwell bound alone (plan more poses than parameters)");
  }
  if (result.holdout_dwells > 0 && result.holdout_rms_px > 1.5 * result.rms_px) {
    result.warnings.push_back("the held-out dwells' residuals (" + format_number(result.holdout_rms_px, 3) +
                              " px) exceed 1.5× the fit's (" + format_number(result.rms_px, 3) +
                              " px): the solution fits noise; plan more poses");
  }
  return result;
}

}  // namespace exoservo::calibration
