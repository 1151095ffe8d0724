// The control tick allocates nothing: controllers, supervisor, reference, the shared tick body,
// and the simulated plant's step (DESIGN.md, Real-time rules). Checked with the counting malloc.
#include <gtest/gtest.h>

#include "alloc_counter.hpp"
#include "exoservo/control/cartesian_tick.hpp"
#include "exoservo/control/controller_file.hpp"
#include "exoservo/control/exercise.hpp"
#include "exoservo/control/therapy_tick.hpp"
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
  for (const char* name : {"pid", "ctc", "smc"}) {
    auto controller = load_controller(testing::shipped_file("controllers", name), nominal_);
    ControlInput in;
    in.state.q = Vector7::Constant(0.4);
    in.reference.q = Vector7::Constant(0.45);
    Vector7 tau;
    AllocationGuard guard;
    for (int k = 0; k < 10; ++k) {
      controller->update(in, tau);
    }
    EXPECT_EQ(guard.count(), 0) << name;
  }
}

TEST_F(ControlRealTime, TheTickBodyAndThePlantStepAllocateNothing) {
  const Exercise ex = load_exercise(testing::shipped_file("exercises", "elbow-flexion-slow"), nominal_.model);
  JointTherapyTick tick(exercise_trajectory(ex), load_controller(testing::shipped_file("controllers", "smc"), nominal_),
                        SafetySupervisor(nominal_.model, SupervisorLimits{}), 0.0005);
  sim::PlantConfig config;
  config.encoder_counts_per_rev = Vector7::Constant(8192);
  const sim::Subject subject = sim::load_subject(testing::shipped_file("subjects", "s1-spastic"));
  sim::SimulatedExoskeleton plant(nominal_.model, config, subject, 0.0005, ex.rest, 1);
  core::TickSample sample;
  plant.advance();  // MuJoCo sizes its arena on the first step
  AllocationGuard guard;
  for (int k = 0; k < 100; ++k) {
    tick(k * 0.0005, plant, sample);
    plant.advance();
  }
  EXPECT_EQ(guard.count(), 0);
  EXPECT_TRUE(sample.tau_sent.allFinite());
}

// The Cartesian tick with adaptive-tde: fusion, prediction, controller (model, pseudo-inverse,
// TDE, adaptation) and supervisor, over the acquiring, settling and exercising phases.
TEST_F(ControlRealTime, TheCartesianTickAndTheAdaptiveControllerAllocateNothing) {
  const CartesianExercise ex = load_cartesian_exercise(testing::shipped_file("exercises", "reaching"), nominal_.model);
  const AdaptiveTdeFile file = load_adaptive_tde_file(testing::shipped_file("controllers", "adaptive-tde"));
  for (const CartesianTask task : {CartesianTask::kPosition, CartesianTask::kPose}) {
    CartesianExercise exercise = ex;
    exercise.task = task;
    auto controller = std::make_unique<AdaptiveTdeController>(
        nominal_, adaptive_tde_config(file, nominal_, nominal_.model, exercise, Isometry3::Identity(), 0.0005));
    CartesianTickConfig config;
    config.settle_time = 0.01;
    CartesianTherapyTick tick(exercise, std::move(controller), SafetySupervisor(nominal_.model, SupervisorLimits{}),
                              adaptive::CameraFusion(adaptive::FusionConfig{}), nominal_.model, config);
    sim::PlantConfig plant_config;
    const sim::Subject subject = sim::load_subject(testing::shipped_file("subjects", "s1"));
    sim::SimulatedExoskeleton plant(nominal_.model, plant_config, subject, 0.0005, exercise.rest, 1);
    plant.advance();
    kinematics::Frames frames;
    core::TickSample sample;
    AllocationGuard guard;
    for (int k = 0; k < 400; ++k) {
      const double t = k * 0.0005;
      if (k % 66 == 10) {  // a camera measurement now and then, 5 ms old
        kinematics::forward_kinematics(nominal_.model, plant.read().q, frames);
        core::PoseMeasurement m;
        m.status = core::MeasurementStatus::kValid;
        m.t_capture = t - 0.005;
        m.T_cam_tag = frames.T_base_tool;
        tick.offer(t, m);
      }
      tick(t, plant, sample);
      plant.advance();
    }
    EXPECT_EQ(guard.count(), 0) << (task == CartesianTask::kPose ? "pose" : "position");
    EXPECT_EQ(tick.phase(), CartesianPhase::kExercising);
    EXPECT_TRUE(sample.tau_sent.allFinite());
  }
}

}  // namespace
}  // namespace exoservo::control
