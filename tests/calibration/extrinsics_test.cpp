#include "exoservo/calibration/extrinsics.hpp"

#include <gtest/gtest.h>


#include "exoservo/core/error.hpp"
#include "exoservo/kinematics/regressor.hpp"
#include "extrinsics_scene.hpp"

namespace exoservo::calibration {
namespace {

using core::Isometry3;

using Truth = testing::ExtrinsicsScene;

double angle_deg(const Isometry3& a, const Isometry3& b) {
  return core::rad_to_deg(Eigen::AngleAxisd(a.linear() * b.linear().transpose()).angle());
}

const EstimatedParameter& find(const ExtrinsicsResult& r, const std::string& name) {
  for (const EstimatedParameter& p : r.parameters) {
    if (p.name == name) {
      return p;
    }
  }
  throw std::runtime_error("no parameter " + name);
}

TEST(Extrinsics, RecoversTheCameraTheCuffAndTheArmWithinTheirSigma) {
  const Truth truth;
  const std::vector<ExtrinsicsFrame> frames = truth.dwells(30, 0.2, 7);
  ExtrinsicsOptions options;
  options.kinematics = true;
  const ExtrinsicsResult r = calibrate_extrinsics(truth.nominal, truth.camera, truth.bundle, frames, options);
  // The goals: T_cam_base within 1 mm and 0.1°, the lengths within 1 mm.
  EXPECT_LT((r.T_cam_base.translation() - truth.T_cam_base.translation()).norm(), 0.001);
  EXPECT_LT(angle_deg(r.T_cam_base, truth.T_cam_base), 0.1);
  const EstimatedParameter& de = find(r, "d_e");
  const EstimatedParameter& dw = find(r, "d_w");
  const double de_true = truth.arm.joints[kinematics::kUpperArmJoint - 1].dh.d;
  const double dw_true = truth.arm.joints[kinematics::kForearmJoint - 1].dh.d;
  EXPECT_NEAR(de.value, de_true, std::max(4.0 * de.sigma, 1e-6));
  EXPECT_NEAR(dw.value, dw_true, std::max(4.0 * dw.sigma, 1e-6));
  EXPECT_LT(std::abs(de.value - de_true), 0.001);
  EXPECT_LT(std::abs(dw.value - dw_true), 0.001);
  // The cuff's mounting (its rotation 2°, its offset a few mm), within 4σ of each coordinate.
  const char* bundle_names[] = {"T_tool_bundle.rx", "T_tool_bundle.ry", "T_tool_bundle.rz",
                                "T_tool_bundle.tx", "T_tool_bundle.ty", "T_tool_bundle.tz"};
  const Eigen::AngleAxisd true_rotation(truth.T_tool_bundle.linear());
  const core::Vector3 true_rotation_vector = true_rotation.angle() * true_rotation.axis();
  for (int i = 0; i < 6; ++i) {
    const EstimatedParameter& p = find(r, bundle_names[i]);
    const double true_value = i < 3 ? true_rotation_vector[i] : truth.T_tool_bundle.translation()[i - 3];
    EXPECT_NEAR(p.value, true_value, 4.0 * p.sigma) << p.name;
  }
  EXPECT_LT(angle_deg(r.T_tool_bundle, truth.T_tool_bundle), 0.1);
  const EstimatedParameter& j2 = find(r, "joint 2 offset");
  EXPECT_NEAR(j2.value, 0.005, 4.0 * j2.sigma);
  // Joint 1's offset turns the whole arm about the base's z: the camera's rotation does the same.
  // Joint 7's turns the tool frame: the cuff's mounting does the same. Named, held, warned.
  EXPECT_FALSE(find(r, "joint 1 offset").determined);
  EXPECT_FALSE(find(r, "joint 7 offset").determined);
  EXPECT_EQ(find(r, "joint 1 offset").value, 0.0);
  bool warned = false;
  for (const std::string& w : r.warnings) {
    warned = warned || w.find("joint 1 offset") != std::string::npos;
  }
  EXPECT_TRUE(warned);
  // Residuals at the noise (0.2 px per coordinate), also on dwells the fit did not see.
  EXPECT_LT(r.rms_px, 0.3);
  EXPECT_GT(r.holdout_dwells, 0);
  EXPECT_LT(r.holdout_rms_px, 0.5);
  EXPECT_EQ(r.frame_rms_px.size(), frames.size());
}

TEST(Extrinsics, WithoutKinematicsTheCameraIsBiasedByTheArmsTrueLengths) {
  // The same dwells with the kinematics held at nominal: the residuals show that the arm model
  // is wrong (a 12 mm longer upper arm), which is why --kinematics exists.
  const Truth truth;
  const ExtrinsicsResult r = calibrate_extrinsics(truth.nominal, truth.camera, truth.bundle, truth.dwells(30, 0.2, 7), {});
  EXPECT_GT(r.rms_px, 1.0);
  EXPECT_EQ(r.parameters.size(), 12u);
}

TEST(Extrinsics, DegenerateMotionIsNamed) {
  const Truth truth;
  std::mt19937_64 rng(3);
  const auto message = [&](const std::vector<ExtrinsicsFrame>& frames) {
    try {
      calibrate_extrinsics(truth.nominal, truth.camera, truth.bundle, frames, {});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("solved");
  };
  // Too few dwells.
  std::vector<ExtrinsicsFrame> all = truth.dwells(6, 0.1, 2);
  EXPECT_NE(message({all.begin(), all.begin() + 9}).find("seen in 3 dwells"), std::string::npos);
  // One joint moving (the elbow): every dwell turns the tool about one axis.
  std::vector<ExtrinsicsFrame> one_joint;
  const core::Vector7 base = all.front().q;
  for (int d = 0; d < 8; ++d) {
    core::Vector7 q = base;
    q[3] += 0.08 * (d - 4);
    one_joint.push_back(truth.see(q, d, 0.1, rng));
  }
  EXPECT_NE(message(one_joint).find("one axis"), std::string::npos) << message(one_joint);
  // No turn at all between the dwells (the limiting case of pure translation: the arm's joints
  // cannot translate the hand without turning it, so no real plan translates it purely).
  std::vector<ExtrinsicsFrame> still;
  for (int d = 0; d < 6; ++d) {
    still.push_back(truth.see(base, d, 0.1, rng));
  }
  EXPECT_NE(message(still).find("pure translation"), std::string::npos) << message(still);
  // Frames that never see a bundle tag.
  std::vector<ExtrinsicsFrame> blind = all;
  for (ExtrinsicsFrame& f : blind) {
    f.tags.clear();
  }
  EXPECT_NE(message(blind).find("seen in 0 dwells"), std::string::npos);
}

}  // namespace
}  // namespace exoservo::calibration
