// The adaptive TDE law's options (control/adaptive_tde_controller.hpp); its closed loop is tested
// in tests/sim/cartesian_session_test.cpp.
#include <gtest/gtest.h>

#include <Eigen/QR>
#include <fstream>
#include <iterator>

#include "exoservo/control/controller_file.hpp"
#include "exoservo/core/error.hpp"
#include "exoservo/kinematics/dynamics.hpp"
#include "exoservo/kinematics/jacobian.hpp"
#include "sim_defaults.hpp"

namespace exoservo::control {
namespace {

// Seed 001's k3 read as a 7×7 joint-space gain on s: with the hand on its reference and the arm
// moving only in Ĵ's null space (so ŝ_x = Ĵ q̇ = 0 and, at the posture, η̇_r = 0 and s = q̇), the
// task reading's k3 Ĵᵀ ŝ_x is zero and the joint reading adds exactly −M̄ k3 q̇. The null space
// here is the undamped one from Eigen's orthogonal decomposition, not the law's damped inverse.
TEST(AdaptiveTde, K3InTheJointsDampsTheNullSpaceTheTaskReadingLeavesFree) {
  const kinematics::RobotModel robot = testing::shipped_robot();
  const NominalModel nominal = testing::default_nominal(robot);
  const CartesianExercise exercise = load_cartesian_exercise(testing::shipped_file("exercises", "reaching"), robot);
  AdaptiveTdeFile file = load_adaptive_tde_file(testing::shipped_file("controllers", "adaptive-tde"));
  const auto make = [&](bool joint_space) {
    AdaptiveTdeFile f = file;
    f.gains.k3_joint_space = joint_space;
    return AdaptiveTdeController(nominal,
                                 adaptive_tde_config(f, nominal, robot, CartesianTask::kPosition, exercise.rest, 0.0005));
  };
  AdaptiveTdeController task_reading = make(false);
  AdaptiveTdeController joint_reading = make(true);
  adaptive::EstimatedKinematics model(nominal.model, core::Isometry3::Identity());
  model.evaluate(exercise.rest);
  const Eigen::Matrix<double, 3, 7> J = kinematics::tool_jacobian(model.frames()).topRows<3>();
  const Eigen::Matrix<double, 7, 3> J_pinv = J.completeOrthogonalDecomposition().pseudoInverse();
  const core::Matrix7 N = core::Matrix7::Identity() - J_pinv * J;
  const Vector7 dq = N * (Vector7() << 0.3, -0.2, 0.4, 0.1, -0.3, 0.2, 0.1).finished();
  ASSERT_GT(dq.norm(), 0.1);
  ASSERT_LT((J * dq).norm(), 1e-12);

  ControlInput in;
  in.state.q = exercise.rest;
  in.state.dq = dq;
  in.T_cam_tool = model.T_cam_tool();
  in.cartesian_reference.x = model.T_cam_tool().translation();
  in.cartesian_reference.R = model.T_cam_tool().linear();
  task_reading.reset(in, model);
  joint_reading.reset(in, model);
  Vector7 tau_task;
  Vector7 tau_joint;
  ASSERT_EQ(task_reading.update(in, model, tau_task), ControlStatus::kOk);
  ASSERT_EQ(joint_reading.update(in, model, tau_joint), ControlStatus::kOk);

  core::Matrix7 M_bar = kinematics::mass_matrix(nominal.model, model.frames());
  M_bar.diagonal() += file.gains.armature_fraction * kinematics::armature_of(robot);
  const Vector7 expected = -M_bar * (file.gains.k3 * dq);
  EXPECT_LT((tau_joint - tau_task - expected).norm(), 1e-6 * expected.norm());
  EXPECT_GT(expected.norm(), 1.0);  // N·m: a difference the arm feels
}

TEST(AdaptiveTde, TheK3SpaceIsTaskOrJointAndNothingElse) {
  std::ifstream in(testing::shipped_file("controllers", "adaptive-tde"));
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto with = [&](const std::string& value) {
    std::string t = text;
    t.replace(t.find("  k3: 18"), 8, "  k3: 18\n  k3_space: " + value);
    return load_adaptive_tde_file(testing::write_temp_file("adaptive-tde-k3", t));
  };
  EXPECT_TRUE(with("joint").gains.k3_joint_space);
  EXPECT_FALSE(with("task").gains.k3_joint_space);
  try {
    with("both");
    FAIL() << "accepted k3_space: both";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("k3_space"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("task or joint"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace exoservo::control
