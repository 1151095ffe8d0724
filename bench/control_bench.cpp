// The adaptive visual TDE controller's update() and adapt() with the model evaluation (FK, Jacobian and its
// derivative, pseudo-inverse and its derivative, M0 and the bias, TDE, adaptation): issue 5's goal
// is a median of at most 10 µs. Read the median of --benchmark_repetitions; beside it, the
// joint-space SMC of issue 3 (the same machine, the same run) for scale. The `observer` cases add
// what the tick does with the joint observer on (adaptive/joint_observer.hpp: its update from the
// counts and its drive from the sent torque) and feed TDE the sent torque: issue 14's goal is a
// median of at most 5 µs for the three together. The conventional adaptive controller
// (adaptive-jacobian: its dynamic regressor and both updates) runs in the same harness.
#include <benchmark/benchmark.h>

#include "exoservo/adaptive/joint_observer.hpp"
#include "exoservo/control/controller_file.hpp"
#include "sim_defaults.hpp"

namespace {

using namespace exoservo;

enum class Law { kAdaptiveTde, kAdaptiveTdeObserver, kAdaptiveJacobian };

void BM_CartesianUpdate(benchmark::State& state, control::CartesianTask task, Law law) {
  const bool with_observer = law == Law::kAdaptiveTdeObserver;
  const kinematics::RobotModel robot = testing::shipped_robot();
  const control::NominalModel nominal = testing::default_nominal(robot);
  control::CartesianExercise exercise =
      control::load_cartesian_exercise(testing::shipped_file("exercises", "reaching"), robot);
  control::AdaptiveTdeFile file =
      control::load_adaptive_tde_file(testing::shipped_file("controllers", "adaptive-tde"));
  file.gains.tde_on_sent_torque = with_observer;
  // As the shipped session runs it: 8 Hz, the rotor inertia, the nominal Coulomb friction.
  adaptive::JointObserver observer(0.0005, {8.0, kinematics::armature_of(robot), nominal.coulomb,
                                            nominal.coulomb_smoothing});
  exercise.task = task;
  std::unique_ptr<control::Controller> law_under_test =
      law == Law::kAdaptiveJacobian
          ? control::load_controller(testing::shipped_file("controllers", "adaptive-jacobian"), nominal,
                                     control::TherapyTask::cartesian(exercise), robot, 0.0005)
          : std::make_unique<control::AdaptiveTdeController>(
                nominal, control::adaptive_tde_config(file, nominal, robot, task, exercise.rest, 0.0005));
  control::Controller& controller = *law_under_test;
  // The tick's work for the law: one evaluation of the estimated model, the law (23, 27) and the
  // adaptation (22), with a camera anchor that changes at 30 Hz.
  adaptive::EstimatedKinematics model(nominal.model, core::Isometry3::Identity());
  model.evaluate(exercise.rest);
  adaptive::CameraAnchor anchor;
  anchor.T_cam_tool = model.T_cam_tool();
  anchor.kinematics = model.anchor_at(exercise.rest, core::Vector7::Constant(0.1));  // the state below
  control::ControlInput in;
  in.state.q = exercise.rest;
  in.state.dq = core::Vector7::Constant(0.1);
  in.T_cam_tool = model.T_cam_tool();
  in.cartesian_reference.x = model.T_cam_tool().translation() + core::Vector3(0.01, 0.0, 0.0);
  in.cartesian_reference.dx = core::Vector3(0.05, 0.02, 0.0);
  in.cartesian_reference.R = model.T_cam_tool().linear();
  in.camera.anchor = &anchor;
  controller.reset(in, model);
  core::Vector7 tau = core::Vector7::Zero();
  kinematics::Vector5 gamma = model.gamma();
  observer.reset(0.0, in.state.q);
  long k = 0;
  for (auto _ : state) {
    in.state.q[3] = exercise.rest[3] + 1e-4 * static_cast<double>(k % 100);  // a moving arm
    anchor.t_capture = static_cast<double>(k / 66) / 30.0;                  // a new frame at 30 Hz
    ++k;
    if (with_observer) {
      observer.update(0.0005 * static_cast<double>(k), in.state.q, true);
      in.state.dq = observer.velocity();
      in.ddq = observer.acceleration();
      in.tau_sent = tau;
    }
    model.evaluate(in.state.q);
    benchmark::DoNotOptimize(controller.update(in, model, tau));
    if (with_observer) {
      observer.drive(model.mass_matrix(), model.bias(observer.velocity()), tau);
    }
    controller.adapt(in, model, true, gamma);
    model.set_gamma(gamma);
    benchmark::DoNotOptimize(tau);
  }
}
BENCHMARK_CAPTURE(BM_CartesianUpdate, adaptive_tde_position_3d, control::CartesianTask::kPosition, Law::kAdaptiveTde);
BENCHMARK_CAPTURE(BM_CartesianUpdate, adaptive_tde_pose_6d, control::CartesianTask::kPose, Law::kAdaptiveTde);
BENCHMARK_CAPTURE(BM_CartesianUpdate, adaptive_tde_position_3d_observer, control::CartesianTask::kPosition,
                  Law::kAdaptiveTdeObserver);
BENCHMARK_CAPTURE(BM_CartesianUpdate, adaptive_tde_pose_6d_observer, control::CartesianTask::kPose,
                  Law::kAdaptiveTdeObserver);
BENCHMARK_CAPTURE(BM_CartesianUpdate, adaptive_jacobian_position_3d, control::CartesianTask::kPosition,
                  Law::kAdaptiveJacobian);

void BM_SmcUpdate(benchmark::State& state) {
  const kinematics::RobotModel robot = testing::shipped_robot();
  const control::NominalModel nominal = testing::default_nominal(robot);
  auto controller = control::load_joint_controller(testing::shipped_file("controllers", "smc"), nominal);
  adaptive::EstimatedKinematics model(nominal.model, core::Isometry3::Identity());
  control::ControlInput in;
  in.state.q = core::Vector7::Constant(0.4);
  in.joint_reference.q = core::Vector7::Constant(0.45);
  core::Vector7 tau;
  for (auto _ : state) {
    model.evaluate(in.state.q);
    benchmark::DoNotOptimize(controller->update(in, model, tau));
    benchmark::DoNotOptimize(tau);
  }
}
BENCHMARK(BM_SmcUpdate);

}  // namespace

BENCHMARK_MAIN();
