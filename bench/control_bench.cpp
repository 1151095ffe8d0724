// The adaptive visual TDE controller's update() with the model evaluation (FK, Jacobian and its
// derivative, pseudo-inverse and its derivative, M0 and the bias, TDE, adaptation): issue 5's goal
// is a median of at most 10 µs. Read the median of --benchmark_repetitions; beside it, the
// joint-space SMC of issue 3 (the same machine, the same run) for scale.
#include <benchmark/benchmark.h>

#include "exoservo/control/controller_file.hpp"
#include "sim_defaults.hpp"

namespace {

using namespace exoservo;

void BM_AdaptiveTdeUpdate(benchmark::State& state, control::CartesianTask task) {
  const kinematics::RobotModel robot = testing::shipped_robot();
  const control::NominalModel nominal = testing::default_nominal(robot);
  control::CartesianExercise exercise =
      control::load_cartesian_exercise(testing::shipped_file("exercises", "reaching"), robot);
  exercise.task = task;
  const control::AdaptiveTdeFile file =
      control::load_adaptive_tde_file(testing::shipped_file("controllers", "adaptive-tde"));
  control::AdaptiveTdeController controller(
      nominal, control::adaptive_tde_config(file, nominal, robot, exercise, core::Isometry3::Identity(), 0.0005));
  kinematics::Frames frames;
  kinematics::forward_kinematics(nominal.model, exercise.rest, frames);
  control::CartesianInput in;
  in.state.q = exercise.rest;
  in.state.dq = core::Vector7::Constant(0.1);
  in.T_cam_ee = frames.T_base_tool;
  in.reference.x = frames.T_base_tool.translation() + core::Vector3(0.01, 0.0, 0.0);
  in.reference.dx = core::Vector3(0.05, 0.02, 0.0);
  in.reference.R = frames.T_base_tool.linear();
  in.camera.valid = true;
  in.camera.x = frames.T_base_tool.translation();
  in.camera.q = exercise.rest;
  controller.reset(exercise.rest, frames.T_base_tool);
  core::Vector7 tau;
  long k = 0;
  for (auto _ : state) {
    in.state.q[3] = exercise.rest[3] + 1e-4 * static_cast<double>(k % 100);  // a moving arm
    in.camera.t_capture = static_cast<double>((k++) / 66) / 30.0;            // a new frame at 30 Hz
    benchmark::DoNotOptimize(controller.update(in, tau));
    benchmark::DoNotOptimize(tau);
  }
}
BENCHMARK_CAPTURE(BM_AdaptiveTdeUpdate, position_3d, control::CartesianTask::kPosition);
BENCHMARK_CAPTURE(BM_AdaptiveTdeUpdate, pose_6d, control::CartesianTask::kPose);

void BM_SmcUpdate(benchmark::State& state) {
  const kinematics::RobotModel robot = testing::shipped_robot();
  const control::NominalModel nominal = testing::default_nominal(robot);
  auto controller = control::load_controller(testing::shipped_file("controllers", "smc"), nominal);
  control::ControlInput in;
  in.state.q = core::Vector7::Constant(0.4);
  in.reference.q = core::Vector7::Constant(0.45);
  core::Vector7 tau;
  for (auto _ : state) {
    benchmark::DoNotOptimize(controller->update(in, tau));
    benchmark::DoNotOptimize(tau);
  }
}
BENCHMARK(BM_SmcUpdate);

}  // namespace

BENCHMARK_MAIN();
