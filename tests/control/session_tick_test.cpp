// The one tick: an adaptation law that returns a non-finite estimate never writes it into the
// model, and the exercise stops through the supervisor at the next tick.
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "exoservo/control/exercise.hpp"
#include "exoservo/control/session_tick.hpp"
#include "exoservo/kinematics/dynamics.hpp"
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
  ControlStatus adapt(const ControlInput&, const adaptive::EstimatedKinematics&, bool, Vector5& gamma) noexcept override {
    gamma.setConstant(std::numeric_limits<double>::quiet_NaN());
    return ControlStatus::kNonFinite;
  }

 private:
  std::string name_ = "diverging";
};

class StillRobot final : public core::RobotDriver {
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

// A law that carries the arm's weight (what the still robot reports applying) and adapts
// nothing: the tick's own checks are what is tested.
class WeightLaw final : public Controller {
 public:
  const std::string& name() const noexcept override { return name_; }
  TaskSpace space() const noexcept override { return TaskSpace::kJoint; }
  void reset(const ControlInput&, const adaptive::EstimatedKinematics&) noexcept override {}
  ControlStatus update(const ControlInput&, const adaptive::EstimatedKinematics& model, Vector7& tau) noexcept override {
    tau = kinematics::gravity_torque(model.model(), model.frames());
    return ControlStatus::kOk;
  }
  ControlStatus adapt(const ControlInput&, const adaptive::EstimatedKinematics&, bool, Vector5&) noexcept override {
    return ControlStatus::kOk;
  }

 private:
  std::string name_ = "weight";
};

// The encoder check: a reading that does not change while the reference moves 2° is a stuck
// sensor, but only if the reading is new; a repeated state (none arrived: `fresh` false) is no
// evidence, the link's watchdog judges those. 0.7 s into elbow-flexion-slow the elbow's reference
// has moved 5.2° (cubic, 70° in 4.2 s), past the 2° limit and short of the 10° tracking bound.
TEST(SessionTick, TheEncoderCheckTakesNoEvidenceFromRepeatedStates) {
  const kinematics::RobotModel model = testing::robot_with_subject();
  const Exercise exercise = load_exercise(testing::shipped_file("exercises", "elbow-flexion-slow"), model);
  for (const bool fresh : {false, true}) {
    SessionTick tick(TherapyTask::joint(exercise), std::make_unique<WeightLaw>(), SafetySupervisor(model, SupervisorLimits{}),
                     adaptive::CameraFusion(adaptive::FusionConfig{}),
                     adaptive::EstimatedKinematics(model, core::Isometry3::Identity()), SessionTickConfig{});
    StillRobot robot;
    robot.state.q = exercise.rest;
    robot.state.fresh = fresh;
    kinematics::Frames f;
    kinematics::forward_kinematics(model, exercise.rest, f);
    robot.state.tau = kinematics::gravity_torque(model, f);  // what holds it: no resistance to read
    core::MeasurementMailbox mailbox;
    SessionLog log;
    TickRecord record;
    for (int k = 0; k < 1400; ++k) {
      tick(k * 0.0005, robot, mailbox, log, record);
    }
    const SafetySupervisor& sup = tick.supervisor();
    if (fresh) {
      ASSERT_EQ(sup.event_count(), 1u);
      EXPECT_EQ(sup.event(0).kind, SafetyEventKind::kSensorFault);
      EXPECT_EQ(sup.event(0).joint, 3);
    } else {
      EXPECT_EQ(sup.event_count(), 0u) << to_string(sup.event(0).kind);
    }
  }
}

// With the joint observer, a repeated state (none arrived: `fresh` false) is no measurement: the
// observer predicts through it. The shoulder moves at a constant 0.2 rad/s under a law that
// carries the arm's weight (the model's acceleration is then only C·q̇/M, a few hundredths of a
// rad/s², under 10⁻³ rad/s over the 20 ms below), so the prediction keeps the velocity; the same
// repeated readings taken as new tell the observer the arm has stopped. 0.3 s of elbow-flexion-
// slow moves the elbow's reference 1°, short of the encoder check's 2°.
TEST(SessionTick, TheObserverPredictsThroughRepeatedStates) {
  const kinematics::RobotModel model = testing::robot_with_subject();
  const Exercise exercise = load_exercise(testing::shipped_file("exercises", "elbow-flexion-slow"), model);
  SessionTickConfig config;
  config.observer.bandwidth_hz = 8.0;
  constexpr double kSpeed = 0.2;
  for (const bool flagged : {true, false}) {
    SessionTick tick(TherapyTask::joint(exercise), std::make_unique<WeightLaw>(), SafetySupervisor(model, SupervisorLimits{}),
                     adaptive::CameraFusion(adaptive::FusionConfig{}),
                     adaptive::EstimatedKinematics(model, core::Isometry3::Identity()), config);
    StillRobot robot;
    kinematics::Frames f;
    kinematics::forward_kinematics(model, exercise.rest, f);
    robot.state.tau = kinematics::gravity_torque(model, f);
    core::MeasurementMailbox mailbox;
    SessionLog log;
    TickRecord record;
    int k = 0;
    for (; k < 600; ++k) {  // 0.3 s of fresh states on the ramp
      robot.state.q = exercise.rest;
      robot.state.q[0] += kSpeed * k * 0.0005;
      robot.state.fresh = true;
      tick(k * 0.0005, robot, mailbox, log, record);
    }
    ASSERT_NEAR(record.dq[0], kSpeed, 0.01 * kSpeed) << "the observer has the ramp";
    for (const int last = k + 40; k < last; ++k) {  // 20 ms of the last state repeated
      robot.state.fresh = !flagged;
      tick(k * 0.0005, robot, mailbox, log, record);
    }
    EXPECT_EQ(tick.supervisor().event_count(), 0u);
    if (flagged) {
      EXPECT_NEAR(record.dq[0], kSpeed, 0.01 * kSpeed);
      EXPECT_FALSE(record.fresh);
    } else {
      EXPECT_LT(record.dq[0], 0.9 * kSpeed) << "repeated readings taken as new: the arm seems to stop";
    }
  }
}

// A law that carries the arm's weight plus a step of 5 N·m on the first joint from tick 200, and
// keeps what the tick tells its adapt(): whether the command went out as computed.
class StepLaw final : public Controller {
 public:
  const std::string& name() const noexcept override { return name_; }
  TaskSpace space() const noexcept override { return TaskSpace::kJoint; }
  void reset(const ControlInput&, const adaptive::EstimatedKinematics&) noexcept override {}
  ControlStatus update(const ControlInput&, const adaptive::EstimatedKinematics& model, Vector7& tau) noexcept override {
    tau = kinematics::gravity_torque(model.model(), model.frames());
    tau[0] += ticks_ >= 200 ? 5.0 : 0.0;
    ++ticks_;
    return ControlStatus::kOk;
  }
  ControlStatus adapt(const ControlInput&, const adaptive::EstimatedKinematics&, bool command_applied,
                      Vector5&) noexcept override {
    applied.push_back(command_applied);
    return ControlStatus::kOk;
  }
  std::vector<bool> applied;

 private:
  std::string name_ = "step";
  int ticks_ = 0;
};

class LinkRobot final : public core::RobotDriver {
 public:
  core::RobotState read() noexcept override { return state; }
  void write(const Vector7&) noexcept override {}
  bool link_ok() const noexcept override { return link; }
  core::RobotState state;
  bool link = true;
};

// adapt() is told the command went out as computed only when the supervisor runs and neither
// saturated nor rate-limited it: not for the four ticks a 5 N·m step is rate-limited at 1 N·m per
// tick, and not once the supervisor has stopped.
TEST(SessionTick, AdaptIsToldWhetherTheCommandWentOutAsComputed) {
  const kinematics::RobotModel model = testing::robot_with_subject();
  const Exercise exercise = load_exercise(testing::shipped_file("exercises", "elbow-flexion-slow"), model);
  auto law = std::make_unique<StepLaw>();
  StepLaw* step = law.get();
  SessionTick tick(TherapyTask::joint(exercise), std::move(law), SafetySupervisor(model, SupervisorLimits{}),
                   adaptive::CameraFusion(adaptive::FusionConfig{}),
                   adaptive::EstimatedKinematics(model, core::Isometry3::Identity()), SessionTickConfig{});
  LinkRobot robot;
  robot.state.q = exercise.rest;
  robot.state.fresh = true;
  kinematics::Frames f;
  kinematics::forward_kinematics(model, exercise.rest, f);
  const Vector7 weight = kinematics::gravity_torque(model, f);
  robot.state.tau = weight;
  core::MeasurementMailbox mailbox;
  SessionLog log;
  TickRecord record;
  for (int k = 0; k < 300; ++k) {
    if (k == 250) {
      robot.link = false;  // the communication watchdog stops the session
    }
    tick(k * 0.0005, robot, mailbox, log, record);
  }
  ASSERT_GE(step->applied.size(), 251u);  // the law runs until the stop (it may hand over to the hold after)
  for (int k = 100; k < 200; ++k) {
    EXPECT_TRUE(step->applied[static_cast<std::size_t>(k)]) << k;
  }
  for (int k = 200; k < 204; ++k) {
    EXPECT_FALSE(step->applied[static_cast<std::size_t>(k)]) << k;  // +1, +2, +3, +4 of the 5 N·m
  }
  for (int k = 204; k < 250; ++k) {
    EXPECT_TRUE(step->applied[static_cast<std::size_t>(k)]) << k;
  }
  EXPECT_TRUE(tick.supervisor().stopped());
  for (std::size_t k = 250; k < step->applied.size(); ++k) {
    EXPECT_FALSE(step->applied[k]) << k;
  }
}

}  // namespace
}  // namespace exoservo::control
