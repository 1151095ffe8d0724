#include "exoservo/sim/uncertainty.hpp"

#include <random>

#include "exoservo/core/config_node.hpp"
#include "exoservo/kinematics/regressor.hpp"

namespace exoservo::sim {

KinematicUncertainty parse_uncertainty(const core::ConfigNode& node) {
  node.allow_only({"length_fraction", "tool_fraction", "camera_rotation_deg", "camera_translation_m", "camera_scale"});
  KinematicUncertainty u;
  u.length_fraction = node.at("length_fraction").as_double_in(0.0, 0.5);
  u.tool_fraction = node.at("tool_fraction").as_double_in(0.0, 0.5);
  u.camera_rotation_deg = node.at("camera_rotation_deg").as_double_in(0.0, 10.0);
  u.camera_translation_m = node.at("camera_translation_m").as_double_in(0.0, 0.1);
  u.camera_scale = node.at("camera_scale").as_double_in(-0.2, 0.2);
  return u;
}

kinematics::RobotModel perturb_kinematics(const kinematics::RobotModel& model, const KinematicUncertainty& u,
                                          std::uint64_t seed) {
  std::mt19937_64 rng(seed ^ 0x6b696e656dULL);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  kinematics::Vector5 gamma = kinematics::kinematic_parameters(model);
  gamma[kinematics::kUpperArm] *= 1.0 + u.length_fraction * unit(rng);
  gamma[kinematics::kForearm] *= 1.0 + u.length_fraction * unit(rng);
  const double tool_length = gamma.tail<3>().norm();
  for (int i = 0; i < 3; ++i) {
    gamma[kinematics::kToolX + i] += u.tool_fraction * tool_length * unit(rng);
  }
  return kinematics::with_kinematic_parameters(model, gamma);
}

core::Isometry3 miscalibrate(const core::Isometry3& T_base_cam, const KinematicUncertainty& u, std::uint64_t seed) {
  std::mt19937_64 rng(seed ^ 0x63616c6962ULL);
  std::normal_distribution<double> n(0.0, 1.0);
  const core::Vector3 axis = core::Vector3(n(rng), n(rng), n(rng)).normalized();
  const core::Vector3 shift = core::Vector3(n(rng), n(rng), n(rng)).normalized();
  core::Isometry3 error = core::Isometry3::Identity();
  error.linear() = Eigen::AngleAxisd(core::deg_to_rad(u.camera_rotation_deg), axis).toRotationMatrix();
  error.translation() = u.camera_translation_m * shift;
  return T_base_cam * error;
}

}  // namespace exoservo::sim
