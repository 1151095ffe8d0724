// The control tick allocates nothing: controllers, supervisor, reference, the shared tick body,
// and the simulated plant's step (DESIGN.md, Real-time rules). Checked with the counting malloc.
#include <gtest/gtest.h>

#include "alloc_counter.hpp"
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

}  // namespace
}  // namespace exoservo::control
