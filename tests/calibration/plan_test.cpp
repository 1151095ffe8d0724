#include "exoservo/calibration/plan.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "exoservo/calibration/extrinsics.hpp"
#include "exoservo/control/exercise.hpp"
#include "exoservo/core/error.hpp"
#include "exoservo/kinematics/anthropometrics.hpp"
#include "exoservo/kinematics/dynamic_regressor.hpp"
#include "extrinsics_scene.hpp"

namespace exoservo::calibration {
namespace {

const core::Vector7 kRest = (core::Vector7() << 30, 20, 0, 90, 0, -5, 0).finished() * core::kPi / 180.0;

// Frames at given poses: three per dwell, seen in the synthetic scene.
std::vector<ExtrinsicsFrame> frames_at(const testing::ExtrinsicsScene& scene, const std::vector<core::Vector7>& poses,
                                       std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<ExtrinsicsFrame> frames;
  for (std::size_t d = 0; d < poses.size(); ++d) {
    for (int k = 0; k < 3; ++k) {
      frames.push_back(scene.see(poses[d], static_cast<int>(d), 0.2, rng));
    }
  }
  return frames;
}

double sigma_of(const ExtrinsicsResult& r, const std::string& name) {
  for (const EstimatedParameter& p : r.parameters) {
    if (p.name == name) {
      return p.sigma;
    }
  }
  return -1.0;
}

// The plan is an exercise the loader accepts, every pose shows the cuff, and its 20 dwells
// determine the parameters better than 20 random dwells that also show it.
TEST(CalibrationPlan, IsAValidExerciseAndBeatsRandomPoses) {
  const testing::ExtrinsicsScene scene;
  PlanOptions options;
  options.poses = 20;
  const CalibrationPlan plan = plan_calibration(scene.nominal, scene.camera, scene.bundle, scene.T_cam_base, kRest, options);
  ASSERT_EQ(plan.poses.size(), 20u);
  const std::string path = ::testing::TempDir() + "/plan.yaml";
  std::ofstream(path) << plan_exercise_yaml(plan, scene.nominal, kRest, "calibration-plan", 1.0, 30.0);
  const control::Exercise exercise = control::load_exercise(path, scene.nominal);
  EXPECT_EQ(exercise.waypoints.size(), 20u);
  EXPECT_DOUBLE_EQ(exercise.dwell, 1.0);

  std::mt19937_64 rng(2);
  for (const core::Vector7& q : exercise.waypoints) {
    EXPECT_FALSE(scene.see(q, 0, 0.0, rng).tags.empty());
  }
  ExtrinsicsOptions solve;
  solve.kinematics = true;
  const ExtrinsicsResult planned =
      calibrate_extrinsics(scene.nominal, scene.camera, scene.bundle, frames_at(scene, exercise.waypoints, 3), solve);
  const std::vector<ExtrinsicsFrame> random = scene.dwells(20, 0.2, 3);
  const ExtrinsicsResult unplanned = calibrate_extrinsics(scene.nominal, scene.camera, scene.bundle, random, solve);
  EXPECT_EQ(planned.warnings.size(), 2u);  // joint 1's and joint 7's offsets only
  for (const char* name : {"d_e", "d_w", "T_cam_base.tx", "joint 5 offset"}) {
    EXPECT_GT(sigma_of(planned, name), 0.0) << name;
    EXPECT_LT(sigma_of(planned, name), sigma_of(unplanned, name)) << name;
  }
  EXPECT_LT(sigma_of(planned, "d_e"), 0.0005);  // half a millimetre at 0.2 px of corner noise
}

// Every planned pose holds the arm within 70 % of each joint's rating by the nominal model, here
// evaluated through the dynamic regressor Y(q, 0, 0, 0)·π (not the Newton–Euler pass the planner
// uses); a stricter fraction leaves more candidates out and still plans; the moves between dwells
// are minimum jerk with the acceleration bound.
TEST(CalibrationPlan, EveryPoseIsWithinTheJointsRatingsAndTheMovesAreMinimumJerk) {
  const testing::ExtrinsicsScene scene;
  // The controllers' nominal model: the robot file with the average subject's arm (177 cm, 81 kg).
  const kinematics::RobotModel model = kinematics::with_subject_arm(scene.nominal, kinematics::arm_segments(1.77, 81));
  PlanOptions options;
  const CalibrationPlan plan = plan_calibration(model, scene.camera, scene.bundle, scene.T_cam_base, kRest, options);
  const kinematics::DynamicParameters pi = kinematics::dynamic_parameters(model);
  kinematics::Frames frames;
  kinematics::DynamicRegressor Y;
  double worst = 0.0;
  for (const core::Vector7& q : plan.poses) {
    kinematics::forward_kinematics(model, q, frames);
    kinematics::dynamic_regressor(frames, model.gravity, core::Vector7::Zero(), core::Vector7::Zero(),
                                  core::Vector7::Zero(), Y);
    const core::Vector7 g = Y * pi;
    for (int j = 0; j < core::kDof; ++j) {
      worst = std::max(worst, std::abs(g[j]) / model.joints[static_cast<std::size_t>(j)].limits.max_torque);
    }
  }
  EXPECT_LE(worst, options.torque_fraction + 1e-9);
  EXPECT_GT(plan.candidates_too_heavy, 0);  // the check left some out: it is not vacuous here
  PlanOptions strict = options;
  strict.torque_fraction = 0.6;
  const CalibrationPlan lighter = plan_calibration(model, scene.camera, scene.bundle, scene.T_cam_base, kRest, strict);
  EXPECT_GT(lighter.candidates_too_heavy, plan.candidates_too_heavy);
  strict.torque_fraction = 0.0;
  EXPECT_THROW(plan_calibration(model, scene.camera, scene.bundle, scene.T_cam_base, kRest, strict), InputError);

  const std::string path = ::testing::TempDir() + "/plan-quintic.yaml";
  std::ofstream(path) << plan_exercise_yaml(plan, scene.nominal, kRest, "calibration-plan", 1.0, 30.0);
  const control::Exercise exercise = control::load_exercise(path, scene.nominal);
  EXPECT_EQ(exercise.profile, control::Profile::kQuintic);
  EXPECT_NEAR(exercise.max_acceleration, core::deg_to_rad(kPlanMaxAccelerationDegS2), 1e-12);
}

TEST(CalibrationPlan, ACameraThatCannotSeeTheCuffIsNamed) {
  const testing::ExtrinsicsScene scene;
  // The camera turned half round about its own x: the arm is behind it.
  core::Isometry3 turn = core::Isometry3::Identity();
  turn.linear() = Eigen::AngleAxisd(core::kPi, core::Vector3::UnitX()).toRotationMatrix();
  const core::Isometry3 away = turn * scene.T_cam_base;
  PlanOptions options;
  options.candidates = 300;
  try {
    plan_calibration(scene.nominal, scene.camera, scene.bundle, away, kRest, options);
    FAIL() << "planned with a camera facing away";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("show a cuff tag"), std::string::npos) << e.what();
  }
  options.poses = 3;
  EXPECT_THROW(plan_calibration(scene.nominal, scene.camera, scene.bundle, scene.T_cam_base, kRest, options), InputError);
}

}  // namespace
}  // namespace exoservo::calibration
