#include "exoservo/calibration/plan.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>

#include "exoservo/core/error.hpp"
#include "exoservo/core/number_text.hpp"
#include "exoservo/kinematics/dynamics.hpp"
#include "exoservo/kinematics/forward_kinematics.hpp"
#include "eye_to_hand.hpp"

namespace exoservo::calibration {
namespace {

// The parameters a plan makes observable: all but joint 1's and joint 7's offsets, which no
// motion separates from the camera's and the cuff's rotations.
constexpr std::array<int, 19> kObservable = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 15, 16, 17, 18, 19};

// d(pixels)/d(parameters) of every tag in view at q, by central differences, in px per mm and
// px per mrad; no rows when no tag is in view.
Eigen::MatrixXd visible_jacobian(const Setup& setup, const vision::CameraModel& camera, const vision::TagBundle& bundle,
                                 const Params& x, const core::Vector7& q, const PlanOptions& o) {
  const Isometry3 T_cam_tool = pose_of(x.data() + kCamera) * base_tool(setup, x.data(), q);
  std::vector<TagResidual> seen;
  for (const vision::BundleTag& tag : bundle.tags) {
    const Isometry3 T_cam_tag = T_cam_tool * tag.T_ee_tag;
    if (T_cam_tag.linear().col(2).dot(T_cam_tag.translation().normalized()) < o.min_facing) {
      continue;
    }
    bool inside = true;
    for (const Vector3& c : tag.corners_tag()) {
      const Vector3 p = T_cam_tag * c;
      const core::Vector2 px = p.z() > 0.05 ? camera.project(p) : core::Vector2(-1e9, -1e9);
      inside = inside && px.x() > o.edge_px && px.y() > o.edge_px && px.x() < camera.width - o.edge_px &&
               px.y() < camera.height - o.edge_px;
    }
    if (inside) {
      seen.push_back({&setup, q, tag.T_ee_tag, tag.corners_tag(), {}});
    }
  }
  Eigen::MatrixXd J(8 * static_cast<Eigen::Index>(seen.size()), static_cast<Eigen::Index>(kObservable.size()));
  for (std::size_t c = 0; c < kObservable.size(); ++c) {
    const int i = kObservable[c];
    const double h = 1e-6;
    Params plus = x;
    Params minus = x;
    plus[static_cast<std::size_t>(i)] += h;
    minus[static_cast<std::size_t>(i)] -= h;
    for (std::size_t t = 0; t < seen.size(); ++t) {
      double rp[8];
      double rm[8];
      if (!seen[t](plus.data(), rp) || !seen[t](minus.data(), rm)) {
        return Eigen::MatrixXd(0, static_cast<Eigen::Index>(kObservable.size()));  // a corner at the camera plane
      }
      for (int k = 0; k < 8; ++k) {
        // Residuals are detected − projected: the projection's derivative is minus theirs. Per
        // mm and per mrad: 1e-3 of a metre or a radian.
        J(static_cast<Eigen::Index>(8 * t) + k, static_cast<Eigen::Index>(c)) = -(rp[k] - rm[k]) / (2.0 * h) * 1e-3;
      }
    }
  }
  return J;
}

double log_det(const Eigen::MatrixXd& A) {
  const Eigen::LLT<Eigen::MatrixXd> llt(A);
  if (llt.info() != Eigen::Success) {
    return -1e300;
  }
  return 2.0 * llt.matrixLLT().diagonal().array().log().sum();
}

// Whether the arm's weight at q, by the nominal model, asks every joint for at most `fraction` of
// its rating (a joint without a rating is not checked).
bool within_ratings(const kinematics::RobotModel& nominal, const core::Vector7& q, double fraction,
                    kinematics::Frames& frames) {
  kinematics::forward_kinematics(nominal, q, frames);
  const core::Vector7 g = kinematics::gravity_torque(nominal, frames);
  for (int j = 0; j < core::kDof; ++j) {
    const double rating = nominal.joints[static_cast<std::size_t>(j)].limits.max_torque;
    if (rating > 0.0 && std::abs(g[j]) > fraction * rating) {
      return false;
    }
  }
  return true;
}

}  // namespace

CalibrationPlan plan_calibration(const kinematics::RobotModel& nominal, const vision::CameraModel& camera,
                                 const vision::TagBundle& bundle, const core::Isometry3& T_cam_base,
                                 const core::Vector7& rest, const PlanOptions& o) {
  if (o.poses < 6) {
    throw InputError("--poses: at least 6 poses are needed to determine the extrinsics and the kinematics (got " +
                     std::to_string(o.poses) + ")");
  }
  if (!(o.torque_fraction > 0.0 && o.torque_fraction <= 1.0)) {
    throw InputError("--torque-fraction: expected (0, 1], got " + std::to_string(o.torque_fraction));
  }
  Setup setup;
  setup.nominal = &nominal;
  setup.camera = &camera;
  setup.lengths = kinematics::chain_lengths(nominal);
  Params x{};
  set_pose(T_cam_base, x.data() + kCamera);

  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<core::Vector7> candidates;
  std::vector<Eigen::MatrixXd> info;  // JᵀJ of each candidate
  kinematics::Frames frames;
  int too_heavy = 0;
  for (int n = 0; n < o.candidates; ++n) {
    core::Vector7 q;
    for (int j = 0; j < core::kDof; ++j) {
      const kinematics::JointLimits& l = nominal.joints[static_cast<std::size_t>(j)].limits;
      const double lo = l.lower + core::deg_to_rad(o.margin_deg);
      const double hi = l.upper - core::deg_to_rad(o.margin_deg);
      q[j] = std::clamp(0.5 * (l.lower + l.upper) + o.workspace_fraction * 0.5 * (l.upper - l.lower) * u(rng), lo, hi);
    }
    if (!within_ratings(nominal, q, o.torque_fraction, frames)) {
      ++too_heavy;
      continue;
    }
    const Eigen::MatrixXd J = visible_jacobian(setup, camera, bundle, x, q, o);
    if (J.rows() == 0) {
      continue;
    }
    candidates.push_back(q);
    info.push_back(J.transpose() * J);
  }
  CalibrationPlan plan;
  plan.candidates_visible = static_cast<int>(candidates.size());
  plan.candidates_too_heavy = too_heavy;
  if (plan.candidates_visible < o.poses) {
    throw InputError("plan: only " + std::to_string(plan.candidates_visible) + " of " + std::to_string(o.candidates) +
                     " postures in the workspace show a cuff tag to the camera (" + std::to_string(o.poses) +
                     " poses asked; " + std::to_string(too_heavy) +
                     " others left out as too heavy for a joint): check the camera's placement and the bundle, or "
                     "the torque fraction");
  }
  // Greedy D-optimal design: each pose the one that most raises log det of the information.
  const Eigen::Index n = static_cast<Eigen::Index>(kObservable.size());
  Eigen::MatrixXd I = 1e-6 * Eigen::MatrixXd::Identity(n, n);  // a vanishing prior keeps it invertible
  std::vector<bool> taken(candidates.size(), false);
  std::vector<core::Vector7> chosen;
  for (int k = 0; k < o.poses; ++k) {
    std::size_t best = 0;
    double best_value = -1e301;
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      if (taken[c]) {
        continue;
      }
      const double value = log_det(I + info[c]);
      if (value > best_value) {
        best_value = value;
        best = c;
      }
    }
    taken[best] = true;
    I += info[best];
    chosen.push_back(candidates[best]);
  }
  plan.log_det = log_det(I);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(I);
  plan.weakest_sigma_ratio = 1.0 / std::sqrt(std::max(1e-300, eig.eigenvalues()[0]));
  // Visiting order: nearest remaining pose first, from the rest posture.
  core::Vector7 at = rest;
  while (!chosen.empty()) {
    std::size_t next = 0;
    for (std::size_t c = 1; c < chosen.size(); ++c) {
      if ((chosen[c] - at).cwiseAbs().maxCoeff() < (chosen[next] - at).cwiseAbs().maxCoeff()) {
        next = c;
      }
    }
    at = chosen[next];
    plan.poses.push_back(at);
    chosen.erase(chosen.begin() + static_cast<std::ptrdiff_t>(next));
  }
  return plan;
}

std::string plan_exercise_yaml(const CalibrationPlan& plan, const kinematics::RobotModel& model, const core::Vector7& rest,
                               const std::string& name, double dwell_s, double max_velocity_deg_s) {
  const auto number = [](double v) {  // to a hundredth (of a degree, a second)
    std::string s;
    core::append_number(s, std::round(v * 100.0) / 100.0);
    return s;
  };
  const auto degrees = [&number](double rad) { return number(core::rad_to_deg(rad)); };
  std::string s = "# A calibration plan (exoservo calibrate plan, docs/calibration.md): " +
                  std::to_string(plan.poses.size()) +
                  " poses chosen to make the camera's placement, the cuff's mounting and the arm's lengths and joint "
                  "offsets observable, each with cuff tags facing the camera. Record it (sim/run --record), then "
                  "exoservo calibrate extrinsics DATASET --kinematics.\n";
  std::string quoted_name = name;
  for (char& ch : quoted_name) {
    if (ch == '"' || ch == '\\' || ch == '\n') {
      ch = '_';
    }
  }
  s += "name: \"" + quoted_name + "\"\n";
  s += "description: \"calibration plan, " + std::to_string(plan.poses.size()) + " dwells\"\n";
  s += "space: joint\nprofile: quintic\ncalibration: true\n";
  s += "max_velocity_deg_s: " + number(max_velocity_deg_s) + "\n";
  s += "max_acceleration_deg_s2: " + number(kPlanMaxAccelerationDegS2) + "\n";
  s += "repetitions: 1\n";
  s += "dwell_s: " + number(dwell_s) + "\n";
  s += "rest_deg: [";
  for (int j = 0; j < core::kDof; ++j) {
    s += (j > 0 ? ", " : "") + degrees(rest[j]);
  }
  s += "]\nwaypoints:\n";
  for (const core::Vector7& q : plan.poses) {
    s += "  - {";
    for (int j = 0; j < core::kDof; ++j) {
      s += (j > 0 ? ", " : "") + model.joints[static_cast<std::size_t>(j)].name + ": " + degrees(q[j]);
    }
    s += "}\n";
  }
  return s;
}

}  // namespace exoservo::calibration
