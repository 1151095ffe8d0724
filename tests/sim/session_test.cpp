#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "exoservo/control/controller_file.hpp"
#include "exoservo/control/joint_controllers.hpp"
#include "exoservo/kinematics/anthropometrics.hpp"
#include "exoservo/sim/plant.hpp"
#include "exoservo/sim/session.hpp"
#include "models.hpp"
#include "sim_defaults.hpp"

namespace exoservo::sim {
namespace {

constexpr double kDt = 0.0005;

Subject subject(const std::string& name) { return load_subject(testing::shipped_file("subjects", name)); }

using testing::default_nominal;
using testing::default_plant;

SessionSetup setup_for(const std::string& exercise, const std::string& subject_name) {
  SessionSetup s = testing::session_setup(exercise, subject_name, CameraMode::kOff);
  s.loop.tick.settle_after = 0.5;
  return s;
}

control::Exercise exercise_file(const std::string& name) {
  return control::load_exercise(testing::shipped_file("exercises", name), testing::shipped_robot());
}

TEST(Session, ComputedTorqueOnAPlantEqualToItsModelDecaysAsEquationSevenPredicts) {
  // Plant = model, no friction, no delay, ideal sensors: E satisfies Ë + Kv Ė + Kp E + Ki ∫E = 0.
  const kinematics::RobotModel model = testing::robot_with_subject();
  PlantConfig c = testing::ideal_plant();
  c.end_stop_margin = 1.0;
  const Vector7 q_ref = (Vector7() << 0.6, 0.5, 0.0, 1.2, 0.0, 0.0, 0.0).finished();
  const Vector7 e0 = Vector7::Constant(0.05);
  SimulatedExoskeleton plant(model, c, subject("s1"), kDt, q_ref - e0, 1);
  control::NominalModel nominal;
  nominal.model = model;
  const double kp = 100;
  const double kv = 20;
  const double ki = 200;
  control::ComputedTorqueController ctc({Vector7::Constant(kp), Vector7::Constant(kv), Vector7::Constant(ki)}, nominal);
  adaptive::EstimatedKinematics estimated(model, core::Isometry3::Identity());
  // The linear error dynamics, integrated finely: state (∫E, E, Ė), E(0) = e0, Ė(0) = 0.
  double integral = 0;
  double E = 0.05;
  double E_dot = 0;
  double max_deviation = 0;
  for (int k = 0; k < 4000; ++k) {
    control::ControlInput in;
    in.state = plant.read();
    in.joint_reference.q = q_ref;
    in.dt = kDt;
    Vector7 tau;
    estimated.evaluate(in.state.q);
    ctc.update(in, estimated, tau);
    plant.write(tau);
    plant.advance();
    for (int s = 0; s < 50; ++s) {
      const double h = kDt / 50;
      const double E_ddot = -kv * E_dot - kp * E - ki * integral;
      integral += h * E;
      E += h * E_dot;
      E_dot += h * E_ddot;
    }
    const Vector7 plant_error = q_ref - plant.true_position();
    max_deviation = std::max(max_deviation, (plant_error - Vector7::Constant(E)).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(max_deviation, 0.02 * 0.05);  // within 2 % of the initial error, all along
  EXPECT_LT(std::abs(E), 0.1 * 0.05);     // and the prediction itself has decayed by 90 %
}

TEST(Session, SlidingModeReachesItsBoundaryLayerAndStaysInIt) {
  SessionSetup s = setup_for("elbow-flexion-slow", "s1");
  const control::NominalModel nominal = default_nominal(s.loop.robot);
  auto law = control::load_joint_controller(testing::shipped_file("controllers", "smc"), nominal);
  adaptive::EstimatedKinematics estimated(nominal.model, core::Isometry3::Identity());
  const control::Exercise exercise = exercise_file("elbow-flexion-slow");
  auto* smc = dynamic_cast<control::SlidingModeController*>(law.get());
  ASSERT_NE(smc, nullptr);
  const control::SmcGains gains{(Vector7() << 15, 15, 15, 15, 15, 10, 10).finished(),
                                (Vector7() << 350, 300, 330, 550, 2200, 3000, 3700).finished(),
                                (Vector7() << 1.75, 1.5, 1.65, 2.75, 11, 15, 18.5).finished()};
  // Start 20° off on the elbow: Σ = 15 · 0.35 rad/s, outside the 2.75 rad/s layer.
  Vector7 q0 = exercise.rest;
  q0[3] -= core::deg_to_rad(20);
  const kinematics::RobotModel true_model = make_true_model(s.loop.robot, s.subject, s.plant, 1);
  SimulatedExoskeleton plant(true_model, s.plant, s.subject, kDt, q0, 1);
  const control::JointTrajectory reference = control::exercise_trajectory(exercise);
  // Reaching: Σ starts outside; from some time on it never leaves again (the boundary layer is
  // invariant once reached, Slotine & Li §7.2). The delay and lag allow a brief overshoot at
  // the edge on the way in, so "reached" is the last time Σ was outside.
  double last_outside = -1;
  bool started_outside = false;
  for (int k = 0; k < 20000; ++k) {
    const double t = k * kDt;
    control::ControlInput in;
    in.state = plant.read();
    in.state.t = t;
    in.joint_reference = reference.sample(t);
    in.dt = kDt;
    Vector7 tau;
    estimated.evaluate(in.state.q);
    smc->update(in, estimated, tau);
    plant.write(tau);
    plant.advance();
    const bool inside = (smc->sliding_surface().cwiseAbs().array() <= gains.phi.array()).all();
    if (k == 0) {
      started_outside = !inside;
    }
    if (!inside) {
      last_outside = t;
    }
  }
  EXPECT_TRUE(started_outside);
  EXPECT_LT(last_outside, 0.5);  // in the layer within half a second, then for the remaining 9.5 s
}

TEST(Session, TheSameSeedGivesABitIdenticalLogAndAnotherSeedDoesNot) {
  const auto run = [](std::uint64_t seed) {
    SessionSetup s = setup_for("wrist-deviation", "s2");
    control::Exercise e = exercise_file("wrist-deviation");
    e.repetitions = 1;  // a short session: determinism does not need length
    e.waypoints.resize(1);
    s.loop.task = control::TherapyTask::joint(e);
    s.seed = seed;
    return run_session(s, testing::controller_for(s, "ctc"));
  };
  const SessionResult a = run(7);
  const SessionResult b = run(7);
  const SessionResult c = run(8);
  ASSERT_EQ(a.log.size(), b.log.size());
  ASSERT_GT(a.log.size(), 1000u);
  bool identical = true;
  bool differs = false;
  for (std::size_t k = 0; k < a.log.size(); ++k) {
    const control::TickRecord& x = a.log.records()[k];
    const control::TickRecord& y = b.log.records()[k];
    identical = identical && x.t == y.t && x.q == y.q && a.truth[k].q == b.truth[k].q && x.dq == y.dq &&
                x.tau_sent == y.tau_sent && a.truth[k].tau_joint == b.truth[k].tau_joint &&
                a.truth[k].x == b.truth[k].x;
    differs = differs || a.truth[k].q != c.truth[k].q;
  }
  EXPECT_TRUE(identical);
  EXPECT_TRUE(differs);
}

class DefaultPlant : public ::testing::TestWithParam<const char*> {};

TEST_P(DefaultPlant, EachSeed000ControllerCompletesTheSlowElbowExerciseWithoutAStop) {
  SessionSetup s = setup_for("elbow-flexion-slow", "s1");
  const SessionResult r = run_session(s, testing::controller_for(s, GetParam()));
  EXPECT_FALSE(r.stopped);
  EXPECT_TRUE(r.events.empty());
  double max_error = 0;
  for (std::size_t k = 0; k < r.log.size(); ++k) {
    max_error = std::max(max_error, std::abs(r.log.records()[k].q_ref[3] - r.truth[k].q[3]));
  }
  EXPECT_LT(core::rad_to_deg(max_error), 2.0) << GetParam();  // seed 000: ≤ 1° for all three
}

INSTANTIATE_TEST_SUITE_P(Seed000, DefaultPlant, ::testing::Values("pid", "ctc", "smc"));

TEST(Session, ADisturbanceBeyondTheActuatorsStopsTheExerciseSafely) {
  SessionSetup s = setup_for("elbow-flexion-slow", "s1");
  s.plant.disturbance = true;
  s.plant.disturbance_std = Vector7::Constant(40.0);  // far more than any joint can resist
  s.plant.disturbance_bandwidth_hz = 5.0;
  const SessionResult r = run_session(s, testing::controller_for(s, "pid"));
  EXPECT_TRUE(r.stopped);
  ASSERT_FALSE(r.events.empty());
  // After the stop the supervisor's torque is finite; the session ends when its hold has run (as
  // `run` ends, and brakes the robot), not with the arm left to fall.
  for (const control::TickRecord& record : r.log.records()) {
    ASSERT_TRUE(record.tau_sent.allFinite());
  }
  EXPECT_EQ(r.log.records().back().safety, control::SafetyState::kStopped);
  EXPECT_NEAR(r.log.records().back().t - r.events.front().t, s.loop.supervisor.hold_time, 2 * s.loop.tick.dt);
}

TEST(Session, TheTrackingErrorBoundStopsAnArmThatDoesNotFollow) {
  // CTC tracks this exercise within about 0.3° (docs/results.md): a bound below that must trip,
  // one well above it must not.
  SessionSetup tight = setup_for("elbow-flexion-slow", "s1");
  tight.loop.supervisor.tracking_error_joint = core::deg_to_rad(0.05);
  const SessionResult stopped = run_session(tight, testing::controller_for(tight, "ctc"));
  ASSERT_FALSE(stopped.events.empty());
  EXPECT_EQ(stopped.events.front().kind, control::SafetyEventKind::kTrackingError);
  EXPECT_GT(stopped.events.front().value, core::deg_to_rad(0.05));
  EXPECT_GE(stopped.events.front().joint, 0);  // the joint, named (a held one may go first)
  SessionSetup loose = setup_for("elbow-flexion-slow", "s1");
  loose.loop.supervisor.tracking_error_joint = core::deg_to_rad(5.0);
  EXPECT_TRUE(run_session(loose, testing::controller_for(loose, "ctc")).events.empty());
}


// The elbow's encoder frozen from t_stuck on, the plant otherwise as it is; the loop's brake
// request reaches the plant (as the robot's firmware would engage its brakes).
class StuckElbowEncoder final : public PlantLink, public core::RobotDriver {
 public:
  explicit StuckElbowEncoder(double t_stuck) : t_stuck_(t_stuck) {}
  core::RobotDriver& attach(SimulatedExoskeleton& plant, const core::Clock&) override {
    plant_ = &plant;
    return *this;
  }
  void before_step(double) noexcept override {}
  void after_step(double t) noexcept override {
    t_ = t;
    braked_ = plant_->brake_engaged();  // the plant does not outlive the session
  }
  core::RobotState read() noexcept override {
    core::RobotState s = plant_->read();
    if (t_ >= t_stuck_) {
      if (!stuck_) stuck_q_ = s.q[3];
      stuck_ = true;
      s.q[3] = stuck_q_;
      s.dq[3] = 0.0;
    }
    return s;
  }
  void write(const core::Vector7& tau) noexcept override { plant_->write(tau); }
  void engage_brakes() noexcept override { plant_->engage_brakes(); }
  bool braked() const { return braked_; }

 private:
  bool braked_ = false;
  double t_stuck_;
  double t_ = 0.0;
  SimulatedExoskeleton* plant_ = nullptr;
  bool stuck_ = false;
  double stuck_q_ = 0.0;
};

// The resistance rule in a session: the spastic subject's catch, when the fast exercise stretches
// the elbow, pauses the exercise; the reference decelerates and stands still, and once the catch
// has released the exercise goes on where it stopped and runs to its end.
TEST(Session, ASpasticCatchPausesTheExerciseWhichThenResumesAndRunsToItsEnd) {
  SessionSetup s = setup_for("elbow-flexion-fast", "s1-spastic");
  const SessionResult r = run_session(s, testing::controller_for(s, "ctc"));
  EXPECT_FALSE(r.stopped);
  int pauses = 0, resumes = 0;
  for (const control::SafetyEvent& e : r.events) {
    EXPECT_FALSE(control::stops_session(e.kind)) << control::to_string(e.kind) << " at " << e.t;
    if (e.kind == control::SafetyEventKind::kResistancePause) {
      ++pauses;
      EXPECT_EQ(e.joint, 3);  // the elbow
    }
    resumes += e.kind == control::SafetyEventKind::kResumed ? 1 : 0;
  }
  EXPECT_GE(pauses, 1);
  EXPECT_EQ(resumes, pauses);
  // Paused, the reference stands still; it never jumps (the task's clock ramps).
  double dq_step_max = 0.0;  // the unpaused trajectory's largest change of speed in a tick
  for (double t = 0.0; t < s.loop.task.duration(); t += kDt) {
    dq_step_max = std::max(dq_step_max, std::abs(s.loop.task.joint_sample(t + kDt).dq[3] - s.loop.task.joint_sample(t).dq[3]));
  }
  const auto& records = r.log.records();
  double still = 0.0;  // time at rate 0
  double lag = 0.0;    // time the task's clock fell behind the loop's (the ramps too)
  for (std::size_t k = 1; k < records.size(); ++k) {
    const control::TickRecord& a = records[k - 1];
    const control::TickRecord& b = records[k];
    if (a.task_rate == 0.0 && b.task_rate == 0.0) {
      EXPECT_LT((a.q_ref - b.q_ref).cwiseAbs().maxCoeff(), 1e-12) << b.t;
      EXPECT_EQ(b.dq_ref, Vector7::Zero());
      EXPECT_FALSE(b.tracking) << b.t << ": a stopped reference is not tracked (the report's tracking phase)";
      still += b.t - a.t;
    }
    lag += (1.0 - 0.5 * (a.task_rate + b.task_rate)) * (b.t - a.t);
    // The reference's speed changes by its own acceleration (at most the unpaused trajectory's,
    // per tick) and by the ramp's (at most the exercise's 60°/s over the ramp time) only;
    // stopping it at once would change it by up to 1 rad/s in one tick.
    const double ramp = core::deg_to_rad(60.0) / s.loop.tick.pause_ramp_time;
    EXPECT_LE(std::abs(b.dq_ref[3] - a.dq_ref[3]), ramp * kDt + dq_step_max + 1e-12) << b.t;
  }
  EXPECT_GT(still, 0.5);
  // The whole reference ran, and the session ended when it had: on the task's clock, at the tick
  // the unpaused session ends at (its reference and settle time), within the loops' tick budget.
  control::SessionTickConfig c = s.loop.tick;
  c.dt = s.loop.tick.dt;
  c.settle_after = s.loop.tick.settle_after;
  const double unpaused_end = static_cast<double>(s.loop.task.max_ticks(s.loop.tick.settle_after, c.settle_time, s.loop.tick.dt) - 1) * s.loop.tick.dt;
  EXPECT_NEAR(records.back().t - lag, unpaused_end, 1.5 * kDt);
  EXPECT_LT(static_cast<std::int64_t>(records.size()), control::session_max_ticks(s.loop.task, c, s.loop.supervisor));
  EXPECT_NEAR(records.back().q_ref[3], s.loop.task.joint_sample(s.loop.task.duration()).q[3], 1e-9);
}

// Progress (the command line's bar) is the task's: it never goes back, stands still while paused,
// and has reached its end when the session does, not at the tick budget's pause allowance.
TEST(Session, TheProgressFollowsTheTasksClockThroughPauses) {
  SessionSetup s = setup_for("elbow-flexion-fast", "s1-spastic");
  std::vector<double> reported;
  const SessionResult r =
      run_session(s, testing::controller_for(s, "ctc"), [&reported](double f) { reported.push_back(f); });
  ASSERT_GT(reported.size(), 10u);
  EXPECT_TRUE(std::is_sorted(reported.begin(), reported.end()));
  EXPECT_EQ(reported.back(), 1.0);
  // The last report before the final one: within a report's interval (1/200 of the budget) of
  // the end. The ticks' own fraction would be short of it by the unused pause budget.
  EXPECT_GT(reported[reported.size() - 2], 0.98);
  int pauses = 0;
  for (const control::SafetyEvent& e : r.events) pauses += e.kind == control::SafetyEventKind::kResistancePause ? 1 : 0;
  EXPECT_GE(pauses, 1);
}

TEST(Session, TheSameExerciseWithoutTheCatchDoesNotPause) {
  for (const char* subject_name : {"s1", "s2", "s3"}) {
    SessionSetup s = setup_for("elbow-flexion-fast", subject_name);
    const SessionResult r = run_session(s, testing::controller_for(s, "ctc"));
    EXPECT_TRUE(r.events.empty()) << subject_name;
  }
  SessionSetup hypertonia = setup_for("elbow-flexion-fast", "s1-spastic");
  hypertonia.plant.spasticity = false;  // the doubled elbow stiffness stays
  const SessionResult r = run_session(hypertonia, testing::controller_for(hypertonia, "ctc"));
  EXPECT_TRUE(r.events.empty());
}

TEST(Session, AStuckEncoderBrakesInsteadOfHoldingOnItsReading) {
  // The elbow moves at up to 20°/s on this exercise: its reference leaves the frozen reading by
  // the 2° of SupervisorLimits::stall_reference within about 0.1 s, long before the tracking-error
  // bound (10°) or the torque limit's trip would see anything.
  SessionSetup s = setup_for("elbow-flexion-slow", "s1");
  StuckElbowEncoder link(3.0);
  SessionTaps taps;
  taps.link = &link;
  const SessionResult r = run_session(s, testing::controller_for(s, "ctc"), {}, taps);
  ASSERT_FALSE(r.events.empty());
  EXPECT_EQ(r.events.front().kind, control::SafetyEventKind::kSensorFault);
  EXPECT_EQ(r.events.front().joint, 3);
  EXPECT_GT(r.events.front().t, 3.0);
  EXPECT_LT(r.events.front().t, 3.3);
  bool braked = false;
  for (const control::TickRecord& record : r.log.records()) {
    braked = braked || record.safety == control::SafetyState::kBraking;
  }
  EXPECT_TRUE(braked);
  EXPECT_EQ(r.log.records().back().safety, control::SafetyState::kStopped);
  EXPECT_TRUE(link.braked());  // the brakes held by the session's end
  // The true elbow never left its workspace (the hold, trusting the frozen reading, let it go
  // 7° beyond: docs/safety.md).
  const auto& limits = s.loop.robot.joints[3].limits;
  for (const core::TruthSample& t : r.truth) {
    ASSERT_GE(t.q[3], limits.lower);
    ASSERT_LE(t.q[3], limits.upper);
  }
}

}  // namespace
}  // namespace exoservo::sim
