// The control tick allocates nothing: controllers, supervisor, reference, the one tick body,
// and the simulated plant's step (DESIGN.md, Real-time rules). Checked with the counting malloc.
#include <gtest/gtest.h>

#include "alloc_counter.hpp"
#include "exoservo/control/controller_file.hpp"
#include "exoservo/control/exercise.hpp"
#include "exoservo/control/session_tick.hpp"
#include "exoservo/sim/plant.hpp"
#include "models.hpp"

namespace exoservo::control {
namespace {

using testing::AllocationGuard;

class ControlRealTime : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!testing::allocation_counting_available()) {
      GTEST_SKIP() << "allocation counting is unavailable in sanitizer builds";
    }
    nominal_.model = testing::robot_with_subject();
    nominal_.coulomb = Vector7::Constant(0.5);
  }
  NominalModel nominal_;
};

TEST_F(ControlRealTime, EveryControllerUpdateAllocatesNothing) {
  adaptive::EstimatedKinematics model(nominal_.model, Isometry3::Identity());
  for (const char* name : {"pid", "ctc", "smc"}) {
    auto controller = load_joint_controller(testing::shipped_file("controllers", name), nominal_);
    ControlInput in;
    in.state.q = Vector7::Constant(0.4);
    in.joint_reference.q = Vector7::Constant(0.45);
    Vector7 tau;
    AllocationGuard guard;
    for (int k = 0; k < 10; ++k) {
      model.evaluate(in.state.q);
      controller->update(in, model, tau);
    }
    EXPECT_EQ(guard.count(), 0) << name;
  }
}

// A camera measurement now and then (every 66th tick), 5 ms old, of the hand where it is.
void post_camera_now_and_then(int k, double t, const kinematics::RobotModel& model, sim::SimulatedExoskeleton& plant,
                              kinematics::Frames& frames, core::MeasurementMailbox& mailbox) {
  if (k % 66 != 10) return;
  kinematics::forward_kinematics(model, plant.read().q, frames);
  core::PoseMeasurement m;
  m.status = core::MeasurementStatus::kValid;
  m.t_capture = t - 0.005;
  m.T_cam_tag = frames.T_base_tool;
  mailbox.post(m);
}

SessionTick make_tick(const TherapyTask& task, std::unique_ptr<Controller> controller, const NominalModel& nominal,
                      double settle_time, const SupervisorLimits& limits = {}, double observer_hz = 0.0) {
  SessionTickConfig config;
  config.settle_time = settle_time;
  config.observer.bandwidth_hz = observer_hz;
  config.observer.coulomb = nominal.coulomb;  // the observer's whole drive, friction included
  config.observer.coulomb_smoothing = nominal.coulomb_smoothing;
  return SessionTick(task, std::move(controller), SafetySupervisor(nominal.model, limits),
                     adaptive::CameraFusion(adaptive::FusionConfig{}),
                     adaptive::EstimatedKinematics(nominal.model, Isometry3::Identity()), config);
}

// 400 Cartesian ticks (acquiring, settling, exercising) on the plant with the camera now and then,
// under the allocation guard: the allocations counted, and the last record.
struct CartesianTicks {
  long allocations = 0;
  TickRecord record;
};
CartesianTicks run_cartesian_ticks(SessionTick& tick, const kinematics::RobotModel& model, const Vector7& rest,
                                   core::MeasurementMailbox& mailbox) {
  const sim::Subject subject = sim::load_subject(testing::shipped_file("subjects", "s1"));
  sim::SimulatedExoskeleton plant(model, sim::PlantConfig{}, subject, 0.0005, rest, 1);
  plant.advance();
  kinematics::Frames frames;
  SessionLog log;
  CartesianTicks out;
  AllocationGuard guard;
  for (int k = 0; k < 400; ++k) {
    const double t = k * 0.0005;
    post_camera_now_and_then(k, t, model, plant, frames, mailbox);
    tick(t, plant, mailbox, log, out.record);
    plant.advance();
  }
  out.allocations = guard.count();
  return out;
}

TEST_F(ControlRealTime, TheTickBodyAndThePlantStepAllocateNothing) {
  const TherapyTask task =
      TherapyTask::joint(load_exercise(testing::shipped_file("exercises", "elbow-flexion-slow"), nominal_.model));
  SessionTick tick =
      make_tick(task, load_joint_controller(testing::shipped_file("controllers", "smc"), nominal_), nominal_, 1.0);
  sim::PlantConfig config;
  config.encoder_counts_per_rev = Vector7::Constant(8192);
  const sim::Subject subject = sim::load_subject(testing::shipped_file("subjects", "s1-spastic"));
  sim::SimulatedExoskeleton plant(nominal_.model, config, subject, 0.0005, task.rest(), 1);
  core::MeasurementMailbox mailbox;
  SessionLog log;  // no room reserved: records are counted as dropped, nothing allocated
  TickRecord record;
  plant.advance();  // MuJoCo sizes its arena on the first step
  AllocationGuard guard;
  for (int k = 0; k < 100; ++k) {
    tick(k * 0.0005, plant, mailbox, log, record);
    plant.advance();
  }
  EXPECT_EQ(guard.count(), 0);
  EXPECT_TRUE(record.tau_sent.allFinite());
}

// The same tick with adaptive-tde: the mailbox, fusion, prediction, controller (model,
// pseudo-inverse, TDE, adaptation) and supervisor, over the acquiring, settling and exercising
// phases.
TEST_F(ControlRealTime, TheCartesianTickAndTheAdaptiveControllerAllocateNothing) {
  const CartesianExercise ex = load_cartesian_exercise(testing::shipped_file("exercises", "reaching"), nominal_.model);
  // Also with the options of issue 14 on: the joint observer, TDE on the sent torque, k3 in the joints.
  for (const bool options : {false, true})
  for (const CartesianTask kind : {CartesianTask::kPosition, CartesianTask::kPose}) {
    CartesianExercise exercise = ex;
    exercise.task = kind;
    const TherapyTask task = TherapyTask::cartesian(exercise);
    AdaptiveTdeFile file = load_adaptive_tde_file(testing::shipped_file("controllers", "adaptive-tde"));
    file.gains.tde_on_sent_torque = options;
    file.gains.k3_joint_space = options;
    SessionTick tick = make_tick(task,
                                 std::make_unique<AdaptiveTdeController>(
                                     nominal_, adaptive_tde_config(file, nominal_, nominal_.model, kind, exercise.rest, 0.0005)),
                                 nominal_, 0.01, {}, options ? 8.0 : 0.0);
    core::MeasurementMailbox mailbox;
    const CartesianTicks run = run_cartesian_ticks(tick, nominal_.model, exercise.rest, mailbox);
    EXPECT_EQ(run.allocations, 0) << (kind == CartesianTask::kPose ? "pose" : "position") << (options ? ", options" : "");
    EXPECT_EQ(tick.phases().phase(), SessionPhase::kExercising);
    EXPECT_TRUE(run.record.tau_sent.allFinite());
    EXPECT_TRUE(mailbox.prior().has_value());  // the loop published its prediction for the tracker
  }
}

// The same tick with the conventional adaptive controller (its dynamic regressor, both updates).
TEST_F(ControlRealTime, TheAdaptiveJacobianTickAllocatesNothing) {
  const CartesianExercise ex = load_cartesian_exercise(testing::shipped_file("exercises", "reaching"), nominal_.model);
  for (const CartesianTask kind : {CartesianTask::kPosition, CartesianTask::kPose}) {
    CartesianExercise exercise = ex;
    exercise.task = kind;
    const TherapyTask task = TherapyTask::cartesian(exercise);
    SessionTick tick = make_tick(task,
                                 load_controller(testing::shipped_file("controllers", "adaptive-jacobian"), nominal_,
                                                 task, nominal_.model, 0.0005),
                                 nominal_, 0.01);
    core::MeasurementMailbox mailbox;
    const CartesianTicks run = run_cartesian_ticks(tick, nominal_.model, exercise.rest, mailbox);
    EXPECT_EQ(run.allocations, 0) << (kind == CartesianTask::kPose ? "pose" : "position");
    EXPECT_EQ(tick.phases().phase(), SessionPhase::kExercising);
    EXPECT_TRUE(run.record.tau_sent.allFinite());
  }
}

// Paused for resistance: the resistance estimate, the task's clock ramping to a stop and its lag
// history, and the reference standing still, joint and Cartesian. Thresholds far below anything
// the nominal model's mismatch leaves pause each session once the estimate has settled (0.27 s).
TEST_F(ControlRealTime, APausedTickAllocatesNothing) {
  SupervisorLimits limits;
  limits.resistance.threshold = Vector7::Constant(1e-3);
  const sim::Subject subject = sim::load_subject(testing::shipped_file("subjects", "s1"));
  const CartesianExercise reaching =
      load_cartesian_exercise(testing::shipped_file("exercises", "reaching"), nominal_.model);
  const TherapyTask joint_task =
      TherapyTask::joint(load_exercise(testing::shipped_file("exercises", "elbow-flexion-slow"), nominal_.model));
  for (const TherapyTask& task : {joint_task, TherapyTask::cartesian(reaching)}) {
    const char* controller = task.is_cartesian() ? "adaptive-tde" : "ctc";
    SessionTick tick = make_tick(
        task, load_controller(testing::shipped_file("controllers", controller), nominal_, task, nominal_.model, 0.0005),
        nominal_, 0.01, limits);
    sim::SimulatedExoskeleton plant(nominal_.model, sim::PlantConfig{}, subject, 0.0005, task.rest(), 1);
    plant.advance();
    kinematics::Frames frames;
    core::MeasurementMailbox mailbox;
    SessionLog log;
    TickRecord record;
    int paused = 0;
    AllocationGuard guard;
    for (int k = 0; k < 2000; ++k) {
      const double t = k * 0.0005;
      if (task.is_cartesian()) {
        post_camera_now_and_then(k, t, nominal_.model, plant, frames, mailbox);
      }
      tick(t, plant, mailbox, log, record);
      plant.advance();
      paused += record.paused && record.task_rate == 0.0 ? 1 : 0;
    }
    EXPECT_EQ(guard.count(), 0) << controller;
    EXPECT_GT(paused, 500) << controller << ": paused, and the task's clock stopped";
    EXPECT_TRUE(record.tau_sent.allFinite());
  }
}

}  // namespace
}  // namespace exoservo::control
