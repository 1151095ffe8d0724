// The one tick: an adaptation law that returns a non-finite estimate never writes it into the
// model, and the exercise stops through the supervisor at the next tick.
#include <gtest/gtest.h>

#include <limits>

#include "exoservo/control/exercise.hpp"
#include "exoservo/control/session_tick.hpp"
#include "models.hpp"

namespace exoservo::control {
namespace {

// A joint-space law holding still whose adaptation diverges.
class DivergingAdaptation final : public Controller {
 public:
  const std::string& name() const noexcept override { return name_; }
  TaskSpace space() const noexcept override { return TaskSpace::kJoint; }
  void reset(const ControlInput&, const adaptive::EstimatedKinematics&) noexcept override {}
  ControlStatus update(const ControlInput&, const adaptive::EstimatedKinematics&, Vector7& tau) noexcept override {
    tau.setZero();
    return ControlStatus::kOk;
  }
  ControlStatus adapt(const ControlInput&, const adaptive::EstimatedKinematics&, Vector5& gamma) noexcept override {
    gamma.setConstant(std::numeric_limits<double>::quiet_NaN());
    return ControlStatus::kNonFinite;
  }

 private:
  std::string name_ = "diverging";
};

class StillRobot final : public RobotDriver {
 public:
  core::RobotState read() noexcept override { return state; }
  void write(const Vector7&) noexcept override {}
  core::RobotState state;
};

TEST(SessionTick, ANonFiniteEstimateIsNeverAppliedAndStopsTheExercise) {
  const kinematics::RobotModel model = testing::robot_with_subject();
  const Exercise exercise = load_exercise(testing::shipped_file("exercises", "elbow-flexion-slow"), model);
  SessionTick tick(TherapyTask::joint(exercise), std::make_unique<DivergingAdaptation>(),
                   SafetySupervisor(model, SupervisorLimits{}), adaptive::CameraFusion(adaptive::FusionConfig{}),
                   adaptive::EstimatedKinematics(model, core::Isometry3::Identity()), SessionTickConfig{});
  const Vector5 gamma0 = tick.model().gamma();
  StillRobot robot;
  robot.state.q = exercise.rest;
  core::MeasurementMailbox mailbox;
  SessionLog log;
  TickRecord record;
  tick(0.0, robot, mailbox, log, record);
  EXPECT_FALSE(tick.supervisor().stopped());  // the command of this tick had gone before
  EXPECT_EQ(tick.model().gamma(), gamma0);     // the NaN was not written into the model
  EXPECT_TRUE(tick.model().T_cam_tool().matrix().allFinite());
  tick(0.0005, robot, mailbox, log, record);
  EXPECT_TRUE(tick.supervisor().stopped());
  ASSERT_GE(tick.supervisor().event_count(), 1u);
  EXPECT_EQ(tick.supervisor().event(0).kind, SafetyEventKind::kControllerFault);
  EXPECT_TRUE(record.tau_sent.allFinite());
}

}  // namespace
}  // namespace exoservo::control
