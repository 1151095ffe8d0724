// Cartesian sessions end to end (plant → camera → fusion → adaptive-tde → supervisor → plant):
// the same seed gives the same log, camera loss follows the documented fallback, and the shipped
// controller tracks the reaching task on a plant that is not its model.
#include "exoservo/sim/session.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "exoservo/control/adaptive_tde_controller.hpp"
#include "exoservo/control/controller_file.hpp"
#include "exoservo/kinematics/regressor.hpp"
#include "exoservo/report/metrics.hpp"
#include "sim_defaults.hpp"

namespace exoservo::sim {
namespace {

SessionResult run(const SessionSetup& setup, const std::string& controller = "adaptive-tde",
                  double null_space_gain = -1.0) {
  return run_session(setup, testing::controller_for(setup, controller, null_space_gain));
}

SessionSetup setup_for(const std::string& exercise, const std::string& subject, int repetitions = -1) {
  SessionSetup s = testing::session_setup(exercise, subject, CameraMode::kIdeal);
  if (repetitions > 0) {
    s.loop.task = testing::cartesian_task(exercise, repetitions);
  }
  return s;
}

bool measured(const control::TickRecord& r) { return r.phase != control::SessionPhase::kAcquiring; }

double true_rms_error(const SessionResult& r) {
  double sum = 0.0;
  long n = 0;
  for (std::size_t k = 0; k < r.truth.size(); ++k) {
    if (measured(r.log.records()[k])) {
      sum += (r.truth[k].x_ref - r.truth[k].x).squaredNorm();
      ++n;
    }
  }
  return std::sqrt(sum / static_cast<double>(std::max(n, 1L)));
}

bool same_log(const SessionResult& a, const SessionResult& b) {
  if (a.log.size() != b.log.size()) {
    return false;
  }
  for (std::size_t k = 0; k < a.log.size(); ++k) {
    const control::TickRecord& x = a.log.records()[k];
    const control::TickRecord& y = b.log.records()[k];
    if (x.tau_sent != y.tau_sent || a.truth[k].q != b.truth[k].q || x.x_measured != y.x_measured ||
        x.gamma_hat != y.gamma_hat) {
      return false;
    }
  }
  return true;
}

TEST(CartesianSession, TheSameSeedGivesTheSameLogAndAnotherSeedDoesNot) {
  SessionSetup setup = setup_for("hand-to-mouth", "s2", 1);
  const SessionResult a = run(setup);
  const SessionResult b = run(setup);
  EXPECT_TRUE(same_log(a, b));
  setup.seed = 2;
  const SessionResult c = run(setup);
  EXPECT_FALSE(same_log(a, c));
  // Another seed draws another plant: other true lengths, another calibration error.
  EXPECT_NE(kinematics::kinematic_parameters(a.true_model), kinematics::kinematic_parameters(c.true_model));
}

TEST(CartesianSession, AdaptiveTdeTracksTheReachingTaskOnAPlantThatIsNotItsModel) {
  const SessionSetup setup = setup_for("reaching", "s3");
  const SessionResult r = run(setup);
  EXPECT_TRUE(r.finished);
  EXPECT_FALSE(r.stopped);
  // The plant differs: true lengths and tool offset, camera placement and scale.
  const kinematics::Vector5 truth = kinematics::kinematic_parameters(r.true_model);
  const kinematics::Vector5 nominal = kinematics::kinematic_parameters(setup.loop.nominal.model);
  EXPECT_GT((truth - nominal).cwiseAbs().maxCoeff(), 0.005);
  EXPECT_GT((r.T_base_cam_true.translation() - r.T_base_cam_nominal.translation()).norm(), 0.001);
  // Issue 5's goal is 10 mm; the figure is reported by `exoservo compare` (docs/results.md).
  EXPECT_LT(true_rms_error(r), 0.010);
  // The tracking phase the report scores apart (TickRecord::tracking) is the path: unbroken, from
  // the tick the path starts, for the path's duration.
  const auto& records = r.log.records();
  const auto first = std::find_if(records.begin(), records.end(), [](const auto& x) { return x.tracking; });
  const auto last = std::find_if(first, records.end(), [](const auto& x) { return !x.tracking; });
  ASSERT_NE(first, records.end());
  EXPECT_TRUE(std::none_of(last, records.end(), [](const auto& x) { return x.tracking; }));
  EXPECT_NEAR(first->t, r.exercise_start, 1e-12);
  EXPECT_NEAR(static_cast<double>(last - first) * setup.loop.tick.dt, setup.loop.task.duration(), setup.loop.tick.dt);
}

// The conventional controller (Cheah, Liu and Slotine's adaptive Jacobian law) on the same plant:
// it too completes the task within issue 5's 10 mm, on the fused camera estimate and the supervisor
// as adaptive-tde. How the two compare is docs/results.md's Table 4, not a test.
TEST(CartesianSession, AdaptiveJacobianTracksTheReachingTaskOnAPlantThatIsNotItsModel) {
  const SessionSetup setup = setup_for("reaching", "s2");
  const SessionResult r = run(setup, "adaptive-jacobian");
  EXPECT_TRUE(r.finished);
  EXPECT_FALSE(r.stopped);
  EXPECT_LT(true_rms_error(r), 0.010);
}

TEST(CartesianSession, ThePoseTaskHoldsTheHandsOrientationAsTheCameraSeesItNotAsTheCalibrationSays) {
  const SessionResult r = run(setup_for("reach-to-shelf", "s1"));
  EXPECT_TRUE(r.finished);
  const double calibration_error_rad =
      Eigen::AngleAxisd(r.T_base_cam_true.linear().transpose() * r.T_base_cam_nominal.linear()).angle();
  ASSERT_GT(calibration_error_rad, core::deg_to_rad(1.0));
  double sum = 0.0;
  long n = 0;
  for (std::size_t k = 0; k < r.truth.size(); ++k) {
    if (measured(r.log.records()[k])) {
      sum += r.truth[k].orientation_error_rad * r.truth[k].orientation_error_rad;
      ++n;
    }
  }
  // Held through the encoders and the calibrated camera rotation alone, the hand would be off by
  // the calibration error all along; the camera's own orientation closes the loop. What is left
  // is mostly the wrist's stick-slip at rest (docs/results.md, "Joint observer"): over seeds 1–8
  // (docs/experiments/spreads.sh, 2026-12-24, compliant drives) 0.91 ± 0.15° RMS, so one bound is
  // the mean + 4 SD (1.52°), the other the 1.5° the encoders alone would keep.
  const double rms = std::sqrt(sum / static_cast<double>(std::max(n, 1L)));
  EXPECT_LT(rms, core::deg_to_rad(0.909 + 4 * 0.153));
  EXPECT_LT(rms, calibration_error_rad);
}

// The position task leaves four joints free. When the hand is back where it began, after several
// repetitions, the joints must be too, not wherever the redundancy let them wander, and so must
// the elbow's swivel angle.
const core::TruthSample& first_move_start(const SessionResult& r) {
  const double t_start = r.moves.front().first;
  const auto start =
      std::find_if(r.truth.begin(), r.truth.end(), [t_start](const core::TruthSample& s) { return s.t >= t_start; });
  return start == r.truth.end() ? r.truth.back() : *start;
}

double posture_change_over_the_session(const SessionResult& r) {
  return (r.truth.back().q - first_move_start(r).q).cwiseAbs().maxCoeff();
}

double swivel_change_over_the_session(const SessionResult& r) {
  return std::abs(r.truth.back().swivel_rad - first_move_start(r).swivel_rad);
}

TEST(CartesianSession, TheNullSpacePullKeepsTheFreeJointsAndTheElbowSwivelFromDriftingOverRepetitions) {
  const SessionSetup setup = setup_for("reaching", "s1", 6);
  const SessionResult pulled = run(setup);
  const SessionResult free = run(setup, "adaptive-tde", 0.0);  // k_n = 0
  ASSERT_TRUE(pulled.finished);
  ASSERT_TRUE(free.finished);
  const double with_pull = posture_change_over_the_session(pulled);
  const double without_pull = posture_change_over_the_session(free);
  std::printf("largest joint change from the start to the end: %.2f° with the posture pull, %.2f° without\n",
              core::rad_to_deg(with_pull), core::rad_to_deg(without_pull));
  std::printf("elbow swivel change from the start to the end: %.2f° with the posture pull, %.2f° without\n",
              core::rad_to_deg(swivel_change_over_the_session(pulled)),
              core::rad_to_deg(swivel_change_over_the_session(free)));
  EXPECT_LT(with_pull, core::deg_to_rad(1.5));
  EXPECT_GT(without_pull, 2.0 * with_pull);
  // The swivel angle is the human-meaningful part of that posture: the elbow comes back to where
  // it hung at the start.
  EXPECT_LT(swivel_change_over_the_session(pulled), core::deg_to_rad(0.5));
  EXPECT_GT(swivel_change_over_the_session(free), 3.0 * swivel_change_over_the_session(pulled));
}

// What adapting the kinematics (eq. 22) buys (issue 14, item 4): with the true upper-arm and
// forearm lengths up to ±20 % off the robot file, the same law with γ̂ frozen at the nominal
// kinematics (adaptive-tde-fixed) tracks worse, on every seed (the uncertainty is drawn per seed;
// docs/results.md, "Does the adaptation matter", has the rendered-camera table). Only the sign is
// claimed, seed by seed: the size varies with the draw (0.1 to 1.1 mm there).
TEST(CartesianSession, AdaptingTheKinematicsLowersTheErrorWhenTheLengthsAreFarOff) {
  for (int seed : {1, 2, 3}) {
    SessionSetup setup = setup_for("reaching", "s1");
    setup.uncertainty.length_fraction = 0.2;
    setup.seed = static_cast<std::uint64_t>(seed);
    const SessionResult adapted = run(setup, "adaptive-tde");
    const SessionResult frozen = run(setup, "adaptive-tde-fixed");
    ASSERT_TRUE(adapted.finished && frozen.finished) << seed;
    EXPECT_EQ(frozen.log.records().back().gamma_hat, kinematics::kinematic_parameters(setup.loop.nominal.model)) << seed;
    EXPECT_LT(true_rms_error(adapted), true_rms_error(frozen)) << seed;
    std::printf("seed %d: true RMS error %.2f mm adapted, %.2f mm frozen\n", seed, 1e3 * true_rms_error(adapted),
                1e3 * true_rms_error(frozen));
  }
}

// Issue 14, item 1, in the whole loop: the supervisor's rate limit an eighth of the shipped one
// (250 N·m/s, 0.125 N·m per tick), so that it clips about a third of the ticks of `reaching` (the
// start, where the torque ramps up to the arm's weight, and every fast change after it). Fed the
// torque sent, eq. (24) learns the plant, not the limiter: the law's command stays within a few
// N·m of what the limiter lets through and the task runs to its end. Fed its own command, TDE
// learns the clipped part as H, takes it off the next command, which is clipped again: the command
// runs away from the torque sent until the supervisor stops the session on the shoulder's
// torque limit (measured: at 0.13 s, the two 121 N·m apart; with the torque sent, at most 2.4 N·m
// apart after the first 0.25 s).
TEST(CartesianSession, FedTheTorqueSentTdeDoesNotWindUpWhileTheRateLimiterClips) {
  SessionSetup setup = setup_for("reaching", "s1");
  setup.loop.supervisor.torque_rate = 250.0;
  const control::NominalModel nominal = testing::default_nominal(setup.loop.robot);
  const auto run_with = [&](bool on_sent) {
    control::AdaptiveTdeFile file = control::load_adaptive_tde_file(testing::shipped_file("controllers", "adaptive-tde"));
    EXPECT_TRUE(file.gains.tde_on_sent_torque);  // as shipped
    file.gains.tde_on_sent_torque = on_sent;
    return run_session(setup, std::make_unique<control::AdaptiveTdeController>(
                                  nominal, control::adaptive_tde_config(file, nominal, setup.loop.robot,
                                                                        setup.loop.task.cartesian_task(),
                                                                        setup.loop.task.rest(), setup.loop.tick.dt)));
  };
  const SessionResult sent = run_with(true);
  ASSERT_TRUE(sent.finished);
  EXPECT_FALSE(sent.stopped);
  std::size_t clipped = 0;
  double largest_gap = 0.0;  // N·m, once the start's ramp to the arm's weight is over
  for (const control::TickRecord& r : sent.log.records()) {
    const double gap = (r.tau_command - r.tau_sent).norm();
    clipped += gap > 0.0 ? 1 : 0;
    if (r.t > 0.25) {
      largest_gap = std::max(largest_gap, gap);
    }
  }
  const double ticks = static_cast<double>(sent.log.size());
  EXPECT_GT(static_cast<double>(clipped), 0.2 * ticks) << "the limiter must be active for this to test anything";
  // Bounded: what the command moves in the few ticks the limiter takes to catch up. A quarter of
  // the shoulder's 40 N·m rating separates that from a windup, which grows until a limit trips.
  EXPECT_LT(largest_gap, 10.0);
  const SessionResult command = run_with(false);
  EXPECT_TRUE(command.stopped);
  EXPECT_FALSE(command.finished);
}

// Eq. (25) estimates the time-delay error TDE leaves (here mostly the lag of its 5 Hz filter) and
// cancels it, so the arm tracks better. Issue 5 also expects it to smooth the torque; on this
// plant it does not: ε̂ integrates s and adds a little of s's noise (docs/results.md, "Recursive
// estimator", measures it band by band). What is checked is what eq. (25) buys, and that its price
// stays within its spread: over seeds 1–8 on s2 (ideal camera, the shipped session) the ratio with
// to without is 1.178 ± 0.047 for the torque above 10 Hz and 1.054 ± 0.017 for the chattering, so
// the bounds are the mean + 4 SD; the error ratio is 0.91 ± 0.05, below 1 on every draw (0.84 to
// 0.96; `exoservo compare --exercises reaching --controllers adaptive-tde,adaptive-tde-norec
// --subjects s2 --camera ideal --seed N`, N = 1…8, 2026-12-24, compliant drives,
// docs/experiments/spreads.sh). Lower is the claim
// checked for the error.
TEST(CartesianSession, TheRecursiveEstimatorLowersTheTrackingErrorAtASmallCostInFastTorque) {
  const SessionSetup setup = setup_for("reaching", "s2");
  const SessionResult with = run(setup, "adaptive-tde");
  const SessionResult without = run(setup, "adaptive-tde-norec");
  ASSERT_TRUE(with.finished);
  ASSERT_TRUE(without.finished);
  report::RunInfo info;
  info.dt = setup.loop.tick.dt;
  info.cartesian = true;
  const report::Metrics a = report::compute_metrics(report::SessionView(with.log.records(), with.truth), info);
  const report::Metrics b = report::compute_metrics(report::SessionView(without.log.records(), without.truth), info);
  std::printf("true RMS error %.2f vs %.2f mm; torque above 10 Hz %.3f vs %.3f N·m; chattering %.3f vs %.3f N·m\n",
              a.cartesian_rms_m * 1e3, b.cartesian_rms_m * 1e3, a.torque_high_frequency_rms_nm,
              b.torque_high_frequency_rms_nm, a.chattering_nm, b.chattering_nm);
  EXPECT_LT(a.cartesian_rms_m, b.cartesian_rms_m);
  EXPECT_LT(a.torque_high_frequency_rms_nm, (1.178 + 4 * 0.047) * b.torque_high_frequency_rms_nm);
  EXPECT_LT(a.chattering_nm, (1.054 + 4 * 0.017) * b.chattering_nm);
}

// The resistance rule on a Cartesian path: an elbow more spastic than s1-spastic's (a catch from
// 15°/s, not 30°/s, of 4 N·m) catches during the reaches; each pause stops the path where it
// was (the reference stands still, and never moves faster than the unpaused path does), the
// path resumes from there and runs to its end.
TEST(CartesianSession, ASpasticCatchPausesThePathWhichResumesWhereItStoppedAndRunsToItsEnd) {
  SessionSetup setup = setup_for("reaching", "s1-spastic");
  setup.subject.spasticity.threshold_speed = core::deg_to_rad(15.0);
  setup.subject.spasticity.catch_torque = 4.0;
  const SessionResult r = run(setup);
  EXPECT_TRUE(r.finished);
  EXPECT_FALSE(r.stopped);
  int pauses = 0, resumes = 0;
  for (const control::SafetyEvent& e : r.events) {
    EXPECT_FALSE(control::stops_session(e.kind)) << control::to_string(e.kind) << " at " << e.t;
    pauses += e.kind == control::SafetyEventKind::kResistancePause ? 1 : 0;
    resumes += e.kind == control::SafetyEventKind::kResumed ? 1 : 0;
  }
  EXPECT_GE(pauses, 1);
  EXPECT_EQ(resumes, pauses);
  // The unpaused path's top speed, in the base frame (the calibration's rotation keeps lengths).
  double v_max = 0.0;
  for (double tau = 0.0; tau < setup.loop.task.duration(); tau += 1e-3) {
    v_max = std::max(v_max, setup.loop.task.path_sample(tau).dq.norm());
  }
  const auto& records = r.log.records();
  double still = 0.0;
  for (std::size_t k = 1; k < records.size(); ++k) {
    const control::TickRecord& a = records[k - 1];
    const control::TickRecord& b = records[k];
    if (a.phase != control::SessionPhase::kExercising || b.phase != control::SessionPhase::kExercising) continue;
    const double step = (b.x_ref - a.x_ref).norm();
    if (a.task_rate == 0.0 && b.task_rate == 0.0) {
      EXPECT_LT(step, 1e-12) << b.t;
      still += b.t - a.t;
    }
    EXPECT_LE(step, v_max * setup.loop.tick.dt * (1.0 + 1e-6)) << b.t;
  }
  EXPECT_GT(still, 0.5);
}

TEST(CartesianSession, ABriefBlackoutRunsOnTheEncodersAndResumesTracking) {
  SessionSetup setup = setup_for("reaching", "s1");
  setup.camera.blackouts = {{5.0, 5.6}};  // longer than loss_timeout (0.3 s), shorter than 2 s more
  const SessionResult r = run(setup);
  EXPECT_TRUE(r.finished);
  EXPECT_FALSE(r.camera_lost);
  ASSERT_EQ(r.fusion_events.size(), 3u);
  EXPECT_EQ(r.fusion_events[1].to, adaptive::FusionState::kEncoderOnly);
  EXPECT_GT(r.fusion_events[1].t, 5.0 + 0.3);  // the last frame before the blackout, + timeout
  EXPECT_EQ(r.fusion_events[2].to, adaptive::FusionState::kTracking);
  EXPECT_LT(true_rms_error(r), 0.015);  // the encoders carried it through
}

TEST(CartesianSession, ALongBlackoutHoldsThePostureAndReportsTheLoss) {
  SessionSetup setup = setup_for("reaching", "s1");
  setup.camera.blackouts = {{5.0, 100.0}};
  const SessionResult r = run(setup);
  EXPECT_TRUE(r.camera_lost);
  EXPECT_FALSE(r.finished);
  ASSERT_GE(r.fusion_events.size(), 3u);
  EXPECT_EQ(r.fusion_events.back().to, adaptive::FusionState::kLost);
  // Encoder-only for at most 2 s after the timeout, then holding: the joints stay where they were.
  const double lost_at = r.fusion_events.back().t;
  // The last frame's stamp is its capture, off by the stamp noise (up to 4 SD here).
  EXPECT_LT(lost_at, 5.0 + 0.3 + 2.0 + 0.05 + 4 * setup.camera.simulated.timestamp_noise_s);
  // The session holds for PhaseMachine::kHoldTime after the loss, then ends.
  EXPECT_EQ(r.log.records().back().phase, control::SessionPhase::kHolding);
  EXPECT_NEAR(r.truth.back().t - lost_at, control::PhaseMachine::kHoldTime, 0.01);
  // Held: from the loss on no joint moves more than 2° from where it was, and over the hold's last
  // second no joint drifts by more than 0.5°. (The hold's PD on the quantized wrist encoder
  // jitters the wrist by a fraction of a degree at a few degrees per second, printed below: a
  // vibration, not motion; issue 14's velocity observer is the remedy.)
  const core::TruthSample* at_loss = nullptr;
  const core::TruthSample* last_second = nullptr;
  double largest_move = 0.0;
  double speed_sq = 0.0;
  int n = 0;
  for (const core::TruthSample& s : r.truth) {
    if (s.t >= lost_at && at_loss == nullptr) {
      at_loss = &s;
    }
    if (at_loss != nullptr) {
      largest_move = std::max(largest_move, (s.q - at_loss->q).cwiseAbs().maxCoeff());
    }
    if (s.t >= r.truth.back().t - 1.0) {
      last_second = last_second == nullptr ? &s : last_second;
      speed_sq += s.dq.squaredNorm();
      ++n;
    }
  }
  ASSERT_NE(at_loss, nullptr);
  ASSERT_NE(last_second, nullptr);
  std::printf("held: largest joint move %.2f°, drift over the last second %.3f°, RMS joint speed %.2f°/s\n",
              core::rad_to_deg(largest_move),
              core::rad_to_deg((r.truth.back().q - last_second->q).cwiseAbs().maxCoeff()),
              core::rad_to_deg(std::sqrt(speed_sq / std::max(n, 1))));
  EXPECT_LT(largest_move, core::deg_to_rad(2.0));
  EXPECT_LT((r.truth.back().q - last_second->q).cwiseAbs().maxCoeff(), core::deg_to_rad(0.5));
}

}  // namespace
}  // namespace exoservo::sim
