#include "exoservo/calibration/calibration_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "exoservo/calibration/extrinsics.hpp"
#include "exoservo/core/error.hpp"
#include "extrinsics_scene.hpp"

namespace exoservo::calibration {
namespace {

std::string write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// Solved from the synthetic scene, written, read back: the same numbers, and the corrected model
// predicts where the true arm puts the cuff's bundle.
TEST(CalibrationFile, ASolveWrittenAndReadBackPredictsTheTrueBundle) {
  const testing::ExtrinsicsScene scene;
  ExtrinsicsOptions options;
  options.kinematics = true;
  const ExtrinsicsResult r =
      calibrate_extrinsics(scene.nominal, scene.camera, scene.bundle, scene.dwells(30, 0.2, 7), options);
  const CalibrationFile c = calibration_from(r, scene.camera, "kinect-v1.yaml", "plan-dataset", "2026-12-16T15:00:00Z");
  const CalibrationFile back = load_calibration_file(write("calibration.yaml", calibration_yaml(c)));
  EXPECT_TRUE(back.T_base_cam.isApprox(c.T_base_cam, 0.0));
  EXPECT_TRUE(back.T_tool_bundle.isApprox(c.T_tool_bundle, 0.0));
  EXPECT_EQ(back.d_e_correction_m, c.d_e_correction_m);
  EXPECT_EQ(back.joint_offsets_rad, c.joint_offsets_rad);
  EXPECT_EQ(back.held, (std::vector<std::string>{"joint 1 offset", "joint 7 offset"}));
  EXPECT_EQ(back.created, c.created);
  EXPECT_EQ(back.rms_px, c.rms_px);
  EXPECT_TRUE(back.kinematics);
  ASSERT_TRUE(back.camera.has_value());  // the lens, exactly
  EXPECT_EQ(back.camera->fx, scene.camera.fx);
  EXPECT_EQ(back.camera->k3, scene.camera.k3);
  EXPECT_EQ(back.camera->width, scene.camera.width);

  const kinematics::RobotModel corrected = apply_corrections(scene.nominal, back);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (int i = 0; i < 10; ++i) {
    core::Vector7 q;
    for (int j = 0; j < core::kDof; ++j) {
      const kinematics::JointLimits& l = scene.nominal.joints[static_cast<std::size_t>(j)].limits;
      q[j] = 0.5 * (l.lower + l.upper) + u(rng) * (l.upper - l.lower) * 0.6;
    }
    kinematics::Frames truth;
    kinematics::Frames model;
    kinematics::forward_kinematics(scene.arm, q, truth);
    kinematics::forward_kinematics(corrected, q, model);
    // The bundle in the camera, through the calibration, against the truth: within a millimetre.
    const core::Isometry3 T_true = scene.T_cam_base * truth.T_base_tool * scene.T_tool_bundle;
    const core::Isometry3 T_model = back.T_base_cam.inverse() * model.T_base_tool;
    EXPECT_LT((T_true.translation() - T_model.translation()).norm(), 0.001) << i;
  }
}

TEST(CalibrationFile, ACalibrationForAnotherRobotIsRefused) {
  CalibrationFile c;
  c.robot = "ets-marse";
  c.created = "2026-12-16T15:00:00Z";
  const std::string path = write("robot.yaml", calibration_yaml(c));
  const CalibrationFile back = load_calibration_file(path);
  EXPECT_EQ(back.robot, "ets-marse");
  kinematics::RobotModel same;
  same.name = "ets-marse";
  EXPECT_NO_THROW(check_robot(back, same, path));
  kinematics::RobotModel other;
  other.name = "harmony";
  try {
    check_robot(back, other, path);
    FAIL() << "a calibration for another robot was taken";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.key(), "robot");
    EXPECT_NE(std::string(e.what()).find("solved for the robot 'ets-marse', the session's robot is 'harmony'"),
              std::string::npos)
        << e.what();
  }
  CalibrationFile older;  // written before the key existed: taken as it is
  EXPECT_NO_THROW(check_robot(load_calibration_file(write("older.yaml", calibration_yaml(older))), other, path));
}

TEST(CalibrationFile, TheMinimalFormIsACalibrationWithoutCorrections) {
  const CalibrationFile c = load_calibration_file(
      write("minimal.yaml", "T_base_cam: [1, 0, 0, 0.1, 0, 1, 0, 0.2, 0, 0, 1, 0.3, 0, 0, 0, 1]\n"));
  EXPECT_EQ(c.T_base_cam.translation(), core::Vector3(0.1, 0.2, 0.3));
  EXPECT_FALSE(c.kinematics);
  EXPECT_TRUE(c.T_tool_bundle.isApprox(core::Isometry3::Identity()));
}

TEST(CalibrationFile, BadFilesNameTheKey) {
  CalibrationFile c;
  c.created = "now";
  const std::string good = calibration_yaml(c);
  const auto message = [&](const std::string& text) {
    try {
      load_calibration_file(write("bad.yaml", text));
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("read");
  };
  EXPECT_EQ(message(good), "read");
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const std::size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  };
  EXPECT_NE(message(good + "colour: blue\n").find("colour"), std::string::npos);
  EXPECT_NE(message(replaced("exoservo.calibration/1", "exoservo.calibration/9")).find("schema"), std::string::npos);
  EXPECT_NE(message(replaced("T_base_cam: [1, 0, 0", "T_base_cam: [2, 0, 0")).find("rigid"), std::string::npos);
  EXPECT_NE(message(replaced("d_e_correction_m: 0", "d_e_correction_m: 0.5")).find("d_e_correction_m"),
            std::string::npos);
  EXPECT_NE(message(replaced("joint_offsets_rad: [0, 0, 0, 0, 0, 0, 0]", "joint_offsets_rad: [0, 0]"))
                .find("joint_offsets_rad"),
            std::string::npos);
}

}  // namespace
}  // namespace exoservo::calibration
