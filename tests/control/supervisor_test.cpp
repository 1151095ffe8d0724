#include "exoservo/control/supervisor.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "exoservo/kinematics/dynamics.hpp"
#include "exoservo/kinematics/forward_kinematics.hpp"
#include "models.hpp"

namespace exoservo::control {
namespace {

constexpr double kDt = 0.0005;

class Supervisor : public ::testing::Test {
 protected:
  kinematics::RobotModel model_ = testing::robot_with_subject();
  SupervisorLimits limits_;
  core::RobotState state_at(double t) const {
    core::RobotState s;
    s.t = t;
    s.q << 0.5, 0.5, 0.0, 1.5, 0.0, 0.0, 0.0;
    return s;
  }
  /// One tick against a robot whose drives apply what they were sent (the state reports the last
  /// torque sent, as a robot reports what it applied).
  Vector7 step(SafetySupervisor& sup, double t, const Vector7& command, bool ok = true) {
    core::RobotState s = state_at(t);
    s.tau = applied_;
    applied_ = sup.filter(s, command, ok);
    return applied_;
  }
  Vector7 applied_ = Vector7::Zero();
};

TEST_F(Supervisor, PassesACommandWithinTheLimits) {
  SafetySupervisor sup(model_, limits_);
  Vector7 command;
  command << 5, -5, 2, 3, 1, 0.5, -0.5;
  double t = 0.0;
  for (int k = 0; k < 10; ++k, t += kDt) {  // the soft start's ramp (1 N·m per tick)
    step(sup, t, command);
  }
  EXPECT_EQ(step(sup, t, command), command);
  EXPECT_EQ(step(sup, t + kDt, command), command);
  EXPECT_EQ(sup.state(), SafetyState::kRunning);
  EXPECT_EQ(sup.event_count(), 0u);
}

TEST_F(Supervisor, SoftStartTheFirstTorqueIsTheRobotsAndTheRateLimitRampsFromIt) {
  SafetySupervisor sup(model_, limits_);
  core::RobotState s = state_at(0);
  s.tau << 2, -8, 1, 6, 0.5, 0.2, 0;  // the robot's own hold before the session
  const Vector7 first = sup.filter(s, Vector7::Zero(), true);
  EXPECT_EQ(first, s.tau);  // no step at the start
  s.t = kDt;
  const Vector7 second = sup.filter(s, Vector7::Zero(), true);
  const double per_tick = limits_.torque_rate * kDt;
  for (int j = 0; j < core::kDof; ++j) {
    EXPECT_NEAR(second[j], first[j] - std::clamp(first[j], -per_tick, per_tick), 1e-12) << j;
  }
  // A robot that reports more than a drive's rating does not get it sent back.
  SafetySupervisor fresh(model_, limits_);
  core::RobotState over = state_at(0);
  over.tau[3] = 40.0;  // the elbow's rating is 15 N·m
  EXPECT_EQ(fresh.filter(over, Vector7::Zero(), true)[3], 15.0);
}

TEST_F(Supervisor, ARepeatedStateIsNoEvidenceAgainstTheDrive) {
  // The link repeats its last state while none arrives (RobotState::fresh false): its old torque
  // must not count as a drive that does not follow.
  SafetySupervisor sup(model_, limits_);
  Vector7 command = Vector7::Zero();
  command[3] = 10.0;
  double t = 0.0;
  core::RobotState s = state_at(0);
  for (; t < 0.1; t += kDt) {
    s.t = t;
    s.fresh = t < 0.01;  // the state of t = 0.01 s repeated from then on (tau stays old)
    const Vector7 sent = sup.filter(s, command, true);
    if (s.fresh) s.tau = sent;
  }
  EXPECT_EQ(sup.event_count(), 0u);
}

TEST_F(Supervisor, ADriveThatDoesNotApplyItsTorqueBrakes) {
  // The elbow's drive applies 3 N·m of what is sent (a current limit): beyond one tick's rate and
  // 20 % of the 15 N·m rating for 20 ms, the exercise brakes; a shorter mismatch does not.
  for (const double lasting : {0.015, 0.05}) {
    SafetySupervisor sup(model_, limits_);
    applied_.setZero();
    Vector7 command = Vector7::Zero();
    command[3] = 10.0;
    double t = 0.0;
    for (; t < 0.1; t += kDt) {
      core::RobotState s = state_at(t);
      s.tau = applied_;
      const Vector7 sent = sup.filter(s, command, true);
      applied_ = sent;
      if (t >= 0.05 && t < 0.05 + lasting) applied_[3] = std::min(sent[3], 3.0);
    }
    if (lasting < limits_.drive_mismatch_time) {
      EXPECT_EQ(sup.event_count(), 0u);
      continue;
    }
    ASSERT_EQ(sup.event_count(), 1u);
    EXPECT_EQ(sup.event(0).kind, SafetyEventKind::kActuatorFault);
    EXPECT_STREQ(to_string(sup.event(0).kind), "actuator_fault");
    EXPECT_EQ(sup.event(0).joint, 3);
    EXPECT_NEAR(sup.event(0).t, 0.05 + kDt + limits_.drive_mismatch_time, 2 * kDt);
    EXPECT_EQ(sup.state(), SafetyState::kBraking);
  }
}

TEST_F(Supervisor, ASensorFaultBrakesRampingToZeroThenStops) {
  SafetySupervisor sup(model_, limits_);
  double t = 0.0;
  for (; t < 0.05; t += kDt) step(sup, t, Vector7::Constant(4.0));
  sup.request_stop(t, SafetyEventKind::kSensorFault, 3, 0.04, 0.035);
  EXPECT_EQ(sup.state(), SafetyState::kBraking);
  EXPECT_STREQ(to_string(sup.state()), "braking");
  // No hold on a reading that cannot be trusted: the torque ramps to zero at the rate limit.
  Vector7 out = step(sup, t, Vector7::Constant(4.0));  // one tick after the last
  EXPECT_NEAR(out[0], 4.0 - limits_.torque_rate * kDt, 1e-9);
  for (int k = 0; k < 10; ++k) out = step(sup, t += kDt, Vector7::Constant(4.0));
  EXPECT_EQ(out, Vector7::Zero());
  for (; t < 0.05 + limits_.hold_time + 0.01; t += kDt) step(sup, t, Vector7::Constant(4.0));
  EXPECT_EQ(sup.state(), SafetyState::kStopped);
}

TEST_F(Supervisor, RateLimitsTheTorque) {
  SafetySupervisor sup(model_, limits_);
  sup.filter(state_at(0), Vector7::Zero(), true);
  const Vector7 out = sup.filter(state_at(kDt), Vector7::Constant(3.0), true);
  EXPECT_NEAR(out[0], limits_.torque_rate * kDt, 1e-12);  // 1 N·m per tick
  EXPECT_GT(sup.saturated_ticks(), 0u);
}

TEST_F(Supervisor, ClipsABriefExcessAndStopsOnASustainedOne) {
  SafetySupervisor sup(model_, limits_);
  Vector7 command = Vector7::Zero();
  command[3] = 20.0;  // elbow limit 15 N·m
  double t = 0;
  for (; t < 0.02; t += kDt) {
    const Vector7 out = step(sup, t, command);
    EXPECT_LE(std::abs(out[3]), 15.0);
  }
  EXPECT_EQ(sup.state(), SafetyState::kRunning);  // 20 ms above the limit: clipped, not stopped
  for (; t < 0.1; t += kDt) {
    step(sup, t, command);
  }
  ASSERT_EQ(sup.event_count(), 1u);
  EXPECT_EQ(sup.event(0).kind, SafetyEventKind::kTorqueLimit);
  EXPECT_EQ(sup.event(0).joint, 3);
  EXPECT_NEAR(sup.event(0).t, limits_.torque_trip_time, 2 * kDt);
}

TEST_F(Supervisor, StopsAtOnceOnATorqueFarAboveTheLimit) {
  SafetySupervisor sup(model_, limits_);
  Vector7 command = Vector7::Zero();
  command[6] = -100.0;
  sup.filter(state_at(0), command, true);
  ASSERT_EQ(sup.event_count(), 1u);
  EXPECT_EQ(sup.event(0).kind, SafetyEventKind::kTorqueLimit);
  EXPECT_EQ(sup.event(0).joint, 6);
  EXPECT_TRUE(sup.stopped());
}

TEST_F(Supervisor, StopsOnAWorkspaceLimitHoldsThenGoesToZeroTorque) {
  SafetySupervisor sup(model_, limits_);
  core::RobotState s = state_at(0);
  s.q[3] = model_.joints[3].limits.upper - 0.5 * limits_.workspace_margin;  // inside the margin
  sup.filter(s, Vector7::Zero(), true);
  ASSERT_EQ(sup.event_count(), 1u);
  EXPECT_EQ(sup.event(0).kind, SafetyEventKind::kWorkspace);
  EXPECT_EQ(sup.event(0).joint, 3);
  EXPECT_EQ(sup.state(), SafetyState::kHolding);
  // While holding it carries the arm (nonzero gravity torque on the shoulder), rate-limited.
  Vector7 out = Vector7::Zero();
  double t = 0;
  for (; t < 0.5; t += kDt) {
    s.t = t;
    out = sup.filter(s, Vector7::Constant(5.0), true);
  }
  EXPECT_GT(std::abs(out[1]), 1.0);
  for (; t < limits_.hold_time + 0.1; t += kDt) {
    s.t = t;
    out = sup.filter(s, Vector7::Constant(5.0), true);
  }
  EXPECT_EQ(sup.state(), SafetyState::kStopped);
  for (int k = 0; k < 200; ++k) {  // rate-limited down to zero
    t += kDt;
    s.t = t;
    out = sup.filter(s, Vector7::Constant(5.0), true);
  }
  EXPECT_EQ(out, Vector7::Zero());
}

TEST_F(Supervisor, StopsOnAVelocityLimit) {
  SafetySupervisor sup(model_, limits_);
  core::RobotState s = state_at(0);
  s.dq[4] = model_.joints[4].limits.max_velocity * 1.01;
  sup.filter(s, Vector7::Zero(), true);
  ASSERT_EQ(sup.event_count(), 1u);
  EXPECT_EQ(sup.event(0).kind, SafetyEventKind::kVelocity);
  EXPECT_EQ(sup.event(0).joint, 4);
}

TEST_F(Supervisor, NaNInTheStateOrTheCommandNeverLeavesAndStops) {
  for (bool in_state : {true, false}) {
    SafetySupervisor sup(model_, limits_);
    core::RobotState s = state_at(0);
    Vector7 command = Vector7::Constant(1.0);
    if (in_state) {
      s.q[2] = std::numeric_limits<double>::quiet_NaN();
    } else {
      command[5] = std::numeric_limits<double>::infinity();
    }
    const Vector7 out = sup.filter(s, command, true);
    EXPECT_TRUE(out.allFinite());
    ASSERT_EQ(sup.event_count(), 1u);
    EXPECT_EQ(sup.event(0).kind, SafetyEventKind::kNonFinite);
    // Later ticks with NaN still give finite torque.
    s.t = kDt;
    EXPECT_TRUE(sup.filter(s, command, true).allFinite());
  }
}

TEST_F(Supervisor, AControllerFaultStops) {
  SafetySupervisor sup(model_, limits_);
  sup.filter(state_at(0), Vector7::Zero(), false);
  ASSERT_EQ(sup.event_count(), 1u);
  EXPECT_EQ(sup.event(0).kind, SafetyEventKind::kControllerFault);
}

TEST_F(Supervisor, AStopRequestedFromOutsideHoldsThenStopsLikeAViolation) {
  SafetySupervisor sup(model_, limits_);
  step(sup, 0, Vector7::Constant(0.5));  // the soft start: the robot's torque (none), ...
  EXPECT_EQ(step(sup, kDt, Vector7::Constant(0.5)), Vector7::Constant(0.5));  // ... then the ramp
  sup.request_stop(0.2, SafetyEventKind::kOperatorStop);
  ASSERT_EQ(sup.event_count(), 1u);
  EXPECT_EQ(sup.event(0).kind, SafetyEventKind::kOperatorStop);
  EXPECT_STREQ(to_string(sup.event(0).kind), "operator_stop");
  EXPECT_EQ(sup.state(), SafetyState::kHolding);
  // The law's command no longer passes: the hold's torque does, until the hold time has run.
  double t = 0.2;
  for (; t < 0.2 + limits_.hold_time - kDt; t += kDt) {
    EXPECT_NE(sup.filter(state_at(t), Vector7::Constant(0.5), true), Vector7::Constant(0.5));
    EXPECT_EQ(sup.state(), SafetyState::kHolding) << t;
  }
  for (; t < 0.2 + limits_.hold_time + 0.01; t += kDt) {
    sup.filter(state_at(t), Vector7::Constant(0.5), true);
  }
  EXPECT_EQ(sup.state(), SafetyState::kStopped);
  sup.request_stop(t, SafetyEventKind::kCommunication);  // a second cause is recorded, the state stays
  EXPECT_EQ(sup.event_count(), 2u);
  EXPECT_EQ(sup.state(), SafetyState::kStopped);
}

TEST_F(Supervisor, ThePatientsEnvelopeNarrowsTheWorkspaceAndTheSpeeds) {
  PatientEnvelope envelope;
  envelope.set = true;
  envelope.lower[3] = core::deg_to_rad(60.0);
  envelope.upper[3] = core::deg_to_rad(100.0);
  envelope.max_velocity[3] = core::deg_to_rad(30.0);
  {
    SafetySupervisor sup(model_, limits_, envelope);
    core::RobotState s = state_at(0);
    s.q[3] = core::deg_to_rad(99.0);  // inside the patient's range: runs
    sup.filter(s, Vector7::Zero(), true);
    EXPECT_FALSE(sup.stopped());
    s.t = kDt;
    s.q[3] = core::deg_to_rad(101.0);  // inside the robot's, outside the patient's
    sup.filter(s, Vector7::Zero(), true);
    ASSERT_TRUE(sup.stopped());
    EXPECT_EQ(sup.event(0).kind, SafetyEventKind::kWorkspace);
    EXPECT_NEAR(sup.event(0).limit, core::deg_to_rad(100.0), 1e-12);
  }
  {
    SafetySupervisor sup(model_, limits_, envelope);
    core::RobotState s = state_at(0);
    s.dq[3] = core::deg_to_rad(35.0);  // below the robot's speed limit, above the patient's
    sup.filter(s, Vector7::Zero(), true);
    ASSERT_TRUE(sup.stopped());
    EXPECT_EQ(sup.event(0).kind, SafetyEventKind::kVelocity);
    EXPECT_NEAR(sup.event(0).limit, core::deg_to_rad(30.0), 1e-12);
  }
}


TEST_F(Supervisor, ThePatientsHandSpeedLimitStopsAFasterHand) {
  PatientEnvelope envelope;
  envelope.set = true;
  envelope.max_hand_speed = 0.10;  // m/s
  // The hand's speed, independently: finite differences of the tool position along q̇.
  const auto hand_speed = [&](const core::RobotState& s) {
    const double h = 1e-6;
    kinematics::Frames a;
    kinematics::Frames b;
    kinematics::forward_kinematics(model_, s.q, a);
    kinematics::forward_kinematics(model_, s.q + h * s.dq, b);
    return (b.T_base_tool.translation() - a.T_base_tool.translation()).norm() / h;
  };
  for (const double elbow_deg_s : {5.0, 40.0}) {
    SafetySupervisor sup(model_, limits_, envelope);
    core::RobotState s = state_at(0);
    s.dq[3] = core::deg_to_rad(elbow_deg_s);
    const double speed = hand_speed(s);
    sup.filter(s, Vector7::Zero(), true);
    if (speed < envelope.max_hand_speed) {
      EXPECT_FALSE(sup.stopped()) << speed;
      continue;
    }
    ASSERT_TRUE(sup.stopped()) << speed;
    EXPECT_EQ(sup.event(0).kind, SafetyEventKind::kVelocity);
    EXPECT_EQ(sup.event(0).joint, -1);  // the hand, not a joint
    EXPECT_NEAR(sup.event(0).value, speed, 1e-5);
    EXPECT_EQ(sup.event(0).limit, 0.10);
  }
}


// The resistance rule's decisions, on an arm held still: the law commands (and the robot applies)
// its weight (through the nominal model) plus `extra` on the elbow, which the estimate ρ reads
// as resistance. The
// estimate itself is checked against MuJoCo in tests/sim/resistance_test.cpp.
class Resistance : public Supervisor {
 protected:
  Vector7 weight() const {
    kinematics::Frames f;
    kinematics::forward_kinematics(model_, state_at(0).q, f);
    return kinematics::gravity_torque(model_, f);
  }
  /// Runs [t, t_end) with `extra` N·m on the elbow; returns the time of the first event of `kind`, or −1.
  double run(SafetySupervisor& sup, double& t, double t_end, double extra, SafetyEventKind kind) {
    double at = -1.0;
    const std::size_t before = sup.event_count();
    for (; t < t_end; t += kDt) {
      core::RobotState s = state_at(t);
      s.tau = weight();
      s.tau[3] -= extra;  // against the weight: within the drive's rating
      sup.filter(s, s.tau, true);
      for (std::size_t i = before; i < sup.event_count() && at < 0.0; ++i) {
        if (sup.event(i).kind == kind) at = sup.event(i).t;
      }
    }
    return at;
  }
};

TEST_F(Resistance, SustainedResistancePausesAndItsEndResumes) {
  SafetySupervisor sup(model_, limits_);
  const ResistanceLimits& r = limits_.resistance;
  double t = 0.0;
  EXPECT_LT(run(sup, t, 1.0, 0.0, SafetyEventKind::kResistancePause), 0.0);
  EXPECT_LT(sup.resistance().cwiseAbs().maxCoeff(), 1e-6);  // the weight is explained
  const double t_on = t;
  const double pause = run(sup, t, 3.0, 2.0 * r.threshold[3], SafetyEventKind::kResistancePause);
  ASSERT_GT(pause, 0.0);
  EXPECT_TRUE(sup.paused());
  // ρ is taken on the torque sent the tick before, which the rate limit ramps to the step in
  // step/torque_rate (a step half as late, to first order under the 53 ms low-pass); the
  // low-pass reaches the threshold at half the step (T ln 2); then it must be sustained.
  const double T = 1.0 / (2.0 * core::kPi * r.cutoff_hz);
  const double sent_late = kDt + 0.5 * 2.0 * r.threshold[3] / limits_.torque_rate;
  // Decided at each estimate (every `period`): within one of it.
  EXPECT_NEAR(pause - t_on, sent_late + T * std::log(2.0) + r.sustain_time, 2 * kDt + r.period);
  EXPECT_EQ(sup.event(sup.event_count() - 1).joint, 3);
  EXPECT_EQ(sup.state(), SafetyState::kRunning);  // a pause is not a stop
  const double t_off = t;
  const double resumed = run(sup, t, 6.0, 0.0, SafetyEventKind::kResumed);
  ASSERT_GT(resumed, 0.0);
  // Below the threshold after T ln 2, then resume_time of calm.
  EXPECT_NEAR(resumed - t_off, sent_late + T * std::log(2.0) + r.resume_time, 2 * kDt + r.period);
  EXPECT_FALSE(sup.paused());
  EXPECT_EQ(sup.state(), SafetyState::kRunning);
}

TEST_F(Resistance, ABriefCatchDoesNotPause) {
  SafetySupervisor sup(model_, limits_);
  double t = 0.0;
  run(sup, t, 0.5, 0.0, SafetyEventKind::kResistancePause);
  // Three times the threshold for 80 ms: through the low-pass, above it for about 0.10 s, less
  // than sustain_time.
  EXPECT_LT(run(sup, t, 0.58, 3.0 * limits_.resistance.threshold[3], SafetyEventKind::kResistancePause), 0.0);
  EXPECT_LT(run(sup, t, 2.0, 0.0, SafetyEventKind::kResistancePause), 0.0);
  EXPECT_FALSE(sup.paused());
}

// Paused, and the resistance gone but for excursions shorter than sustain_time every 0.4 s (an
// encoder count flipping under the hold): the exercise resumes as it does without them.
TEST_F(Resistance, BriefExcursionsWhilePausedDoNotKeepItPaused) {
  SafetySupervisor sup(model_, limits_);
  const ResistanceLimits& r = limits_.resistance;
  double t = 0.0;
  run(sup, t, 1.0, 0.0, SafetyEventKind::kResistancePause);
  ASSERT_GT(run(sup, t, 2.0, 2.0 * r.threshold[3], SafetyEventKind::kResistancePause), 0.0);
  const double t_off = t;
  double resumed = -1.0;
  bool above = false;  // ρ went above the threshold during the calm: the excursions are real
  while (t < 5.0 && resumed < 0.0) {
    // 20 ms at four times the threshold: through the low-pass 1.3 times it, above it for some
    // 17 ms, a third of glitch_time.
    const bool spike = t - t_off > 0.2 && std::fmod(t - t_off, 0.4) < 0.02;
    resumed = run(sup, t, t + kDt / 2, spike ? 4.0 * r.threshold[3] : 0.0, SafetyEventKind::kResumed);
    above = above || (t - t_off > 0.2 && std::abs(sup.resistance()[3]) > r.threshold[3]);
  }
  EXPECT_TRUE(above);
  ASSERT_GT(resumed, 0.0);
  const double T = 1.0 / (2.0 * core::kPi * r.cutoff_hz);
  const double sent_late = kDt + 0.5 * 2.0 * r.threshold[3] / limits_.torque_rate;
  EXPECT_NEAR(resumed - t_off, sent_late + T * std::log(2.0) + r.resume_time, 2 * kDt + r.period);
}

// A patient who pushes with brief letups: twice the threshold for 80 ms, nothing for 40 ms, over
// and over. Through the low-pass ρ is above the threshold for at most 0.10 s at a time (less than
// sustain_time) and dips below it for at most 20 ms (less than glitch_time): it pauses the
// exercise, and keeps it paused while the pushing goes on.
TEST_F(Resistance, ResistanceWithBriefLetupsPausesAndStaysPaused) {
  SafetySupervisor sup(model_, limits_);
  const ResistanceLimits& r = limits_.resistance;
  double t = 0.0;
  run(sup, t, 1.0, 0.0, SafetyEventKind::kResistancePause);
  const double t_on = t;
  double pause = -1.0, resumed = -1.0;
  double longest_above = 0.0, longest_below = 0.0, since = t;
  bool was_above = false;
  while (t < 4.0) {
    const bool pushing = std::fmod(t - t_on, 0.12) < 0.08;
    const double tick = t;
    run(sup, t, t + kDt / 2, pushing ? 2.0 * r.threshold[3] : 0.0, SafetyEventKind::kResistancePause);
    const bool above = std::abs(sup.resistance()[3]) > r.threshold[3];
    if (tick - t_on > 0.5 && above != was_above) {
      (was_above ? longest_above : longest_below) = std::max(was_above ? longest_above : longest_below, tick - since);
    }
    if (above != was_above) since = tick;
    was_above = above;
  }
  for (std::size_t i = 0; i < sup.event_count(); ++i) {
    const SafetyEvent& e = sup.event(i);
    if (e.kind == SafetyEventKind::kResistancePause && pause < 0.0) pause = e.t;
    if (e.kind == SafetyEventKind::kResumed && resumed < 0.0) resumed = e.t;
  }
  EXPECT_GT(longest_below, 0.0) << "ρ does dip below the threshold";
  EXPECT_LT(longest_below, r.glitch_time);
  EXPECT_LT(longest_above, r.sustain_time);
  EXPECT_GT(pause, 0.0);
  EXPECT_LT(resumed, 0.0);
  EXPECT_TRUE(sup.paused());
}

TEST_F(Resistance, ResistanceThatOutlastsThePauseBudgetStopsTheSession) {
  limits_.resistance.pause_budget = 2.0;
  SafetySupervisor sup(model_, limits_);
  double t = 0.0;
  const double pause = run(sup, t, 1.0, 2.0 * limits_.resistance.threshold[3], SafetyEventKind::kResistancePause);
  ASSERT_GT(pause, 0.0);
  const double stop = run(sup, t, 4.0, 2.0 * limits_.resistance.threshold[3], SafetyEventKind::kResistanceStop);
  ASSERT_GT(stop, 0.0);
  EXPECT_NEAR(stop - pause, limits_.resistance.pause_budget, 2 * kDt + limits_.resistance.period);
  EXPECT_NE(sup.state(), SafetyState::kRunning);
  EXPECT_TRUE(stops_session(SafetyEventKind::kResistanceStop));
  EXPECT_FALSE(stops_session(SafetyEventKind::kResistancePause));
  EXPECT_FALSE(stops_session(SafetyEventKind::kResumed));
}

}  // namespace
}  // namespace exoservo::control
