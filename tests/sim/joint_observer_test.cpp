// The joint observer (adaptive/joint_observer.hpp) against the encoders' filtered difference it
// replaces, on the MuJoCo plant: the plant's true model differs from the observer's nominal one
// (masses, inertias, the subject's arm, friction, the patient's passive joints), its encoders
// count Hall edges, its drives delay and lag the command. The arm follows a sinusoid per joint
// under computed torque on the true state (the test's harness, the same for both estimates), and
// each estimate is scored against the plant's true velocity and its acceleration over each tick:
//   noise: the RMS of the error above 10 Hz (what the loop's gains amplify into the torque);
//   lag: the delay that best aligns the estimate with the truth;
//   RMS: the whole error (below the observer's bandwidth, what the model misses shows here).
#include "exoservo/adaptive/joint_observer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "exoservo/kinematics/dynamics.hpp"
#include "exoservo/sim/plant.hpp"
#include "models.hpp"
#include "sim_defaults.hpp"

namespace exoservo::sim {
namespace {

constexpr double kObserverDt = 0.0005;

struct Scores {
  double rms = 0.0;
  double noise = 0.0;
  double slow = 0.0;  // the RMS of the error below 10 Hz (its first-order 10 Hz low-pass)
  double lag_ms = 0.0;
};

// Scores an estimate of one joint-space signal against the truth, after the first `skip` samples.
Scores score(const std::vector<Vector7>& estimate, const std::vector<Vector7>& truth, std::size_t skip) {
  const auto mse_at = [&](std::size_t lag) {
    double sum = 0.0;
    for (std::size_t k = skip; k < truth.size(); ++k) {
      sum += (estimate[k] - truth[k - lag]).squaredNorm();
    }
    return sum / static_cast<double>(truth.size() - skip);
  };
  Scores s;
  s.rms = std::sqrt(mse_at(0));
  double best = mse_at(0);
  for (std::size_t lag = 1; lag < 80; ++lag) {
    if (const double m = mse_at(lag); m < best) {
      best = m;
      s.lag_ms = static_cast<double>(lag) * kObserverDt * 1000.0;
    }
  }
  // The error above 10 Hz: the error minus its first-order 10 Hz low-pass.
  const double a = std::exp(-2.0 * core::kPi * 10.0 * kObserverDt);
  Vector7 low = Vector7::Zero();
  double high_sq = 0.0;
  double low_sq = 0.0;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    const Vector7 e = estimate[k] - truth[k];
    low = a * low + (1.0 - a) * e;
    if (k >= skip) {
      high_sq += (e - low).squaredNorm();
      low_sq += low.squaredNorm();
    }
  }
  s.noise = std::sqrt(high_sq / static_cast<double>(truth.size() - skip));
  s.slow = std::sqrt(low_sq / static_cast<double>(truth.size() - skip));
  return s;
}

struct Comparison {
  Scores observer_velocity, filter_velocity;
  Scores observer_acceleration, difference_acceleration;
  double worst_tracking = 0.0;  // rad: the harness kept the arm on its sinusoid
  int worst_joint = 0;
};

// The plant's encoder velocity (a backward difference through a 20 Hz first-order low-pass, the
// filter the observer replaces) differenced again is the acceleration the TDE used to take.
// `with_friction`: the observer's model holds the nominal Coulomb friction (as the loop's does).
Comparison compare(double bandwidth_hz, bool with_friction = true) {
  const kinematics::RobotModel robot = testing::shipped_robot();
  const Subject subject = load_subject(testing::shipped_file("subjects", "s1"));
  // Rigid drives: the encoders turn with the links, whose rate the test knows. Through the
  // shipped compliant drives they turn with the rotors, and the links ring against them at 33–200 Hz,
  // which no estimate on the counts can see (tests/sim/transmission_test.cpp).
  PlantConfig plant_config = testing::default_plant();
  plant_config.transmission = false;
  const kinematics::RobotModel truth = make_true_model(robot, subject, plant_config, 3);
  const kinematics::RobotModel nominal = testing::default_nominal(robot).model;
  Vector7 q0;
  q0 << 1.2, 1.2, -0.1, 1.0, 0.0, -0.09, 0.0;  // mid-range: far from the end stops
  const Vector7 amplitude = (Vector7() << 0.3, 0.15, 0.3, 0.3, 0.4, 0.15, 0.3).finished();
  const Vector7 hz = (Vector7() << 0.4, 0.3, 0.6, 0.7, 0.8, 0.9, 1.0).finished();
  SimulatedExoskeleton plant(truth, plant_config, subject, kObserverDt, q0, 3);
  plant.set_state(q0, amplitude.cwiseProduct(2.0 * core::kPi * hz));  // on the sinusoid from the start
  const control::NominalModel friction = testing::default_nominal(robot);
  adaptive::JointObserver observer(kObserverDt, {bandwidth_hz, kinematics::armature_of(robot),
                                                 with_friction ? friction.coulomb : Vector7::Zero(),
                                                 friction.coulomb_smoothing});
  kinematics::Frames true_frames;
  kinematics::Frames frames;
  std::vector<Vector7> v_true, v_observer, v_filter, a_true, a_observer, a_difference;
  Vector7 v_true_previous = Vector7::Zero();
  Vector7 v_filter_previous = Vector7::Zero();
  Comparison c;
  for (int k = 0; k < 12000; ++k) {  // 6 s
    const double t = k * kObserverDt;
    const core::RobotState state = plant.read();
    observer.update(t, state.q, true);
    const Vector7 v = plant.true_velocity();
    if (k > 0) {
      v_true.push_back(v);
      v_observer.push_back(observer.velocity());
      v_filter.push_back(state.dq);
      a_true.push_back((v - v_true_previous) / kObserverDt);
      a_observer.push_back(observer.acceleration());
      a_difference.push_back((state.dq - v_filter_previous) / kObserverDt);
    }
    v_true_previous = v;
    v_filter_previous = state.dq;
    // The harness: computed torque on the true model and state, toward the sinusoid.
    const Eigen::Array<double, 7, 1> w = 2.0 * core::kPi * hz.array();
    const Eigen::Array<double, 7, 1> phase = w * t;
    const Vector7 q_ref = q0 + (amplitude.array() * phase.sin()).matrix();
    const Vector7 dq_ref = (amplitude.array() * w * phase.cos()).matrix();
    const Vector7 ddq_ref = (-amplitude.array() * w * w * phase.sin()).matrix();
    const Vector7 q = plant.true_position();
    int worst_joint = 0;
    const double e = (q_ref - q).cwiseAbs().maxCoeff(&worst_joint);
    if (e > c.worst_tracking) {
      c.worst_tracking = e;
      c.worst_joint = worst_joint;
    }
    kinematics::forward_kinematics(truth, q, true_frames);
    const Vector7 tau = kinematics::inverse_dynamics(truth, true_frames, v,
                                                     ddq_ref + 400.0 * (q_ref - q) + 40.0 * (dq_ref - v));
    plant.write(tau);
    kinematics::forward_kinematics(nominal, state.q, frames);
    observer.drive(kinematics::mass_matrix(nominal, frames),
                   kinematics::inverse_dynamics(nominal, frames, observer.velocity(), Vector7::Zero()), tau);
    plant.advance();
  }
  const std::size_t skip = 1000;
  c.observer_velocity = score(v_observer, v_true, skip);
  c.filter_velocity = score(v_filter, v_true, skip);
  c.observer_acceleration = score(a_observer, a_true, skip);
  c.difference_acceleration = score(a_difference, a_true, skip);
  return c;
}

void print(const char* what, const Scores& s) {
  std::printf("  %-34s RMS %9.4f  above 10 Hz %9.4f  below %9.4f  lag %4.1f ms\n", what, s.rms, s.noise, s.slow,
              s.lag_ms);
}

// The bandwidth the shipped session runs (config/sim/default.yaml; docs/results.md measures others).
TEST(JointObserver, IsLessNoisyAndLaterFreeThanTheFilteredDifferenceOnTheMuJoCoPlant) {
  const Comparison c = compare(8.0);
  ASSERT_LT(c.worst_tracking, 0.05) << "joint " << c.worst_joint + 1;  // the harness held the arm on its path
  print("velocity, observer 8 Hz (rad/s)", c.observer_velocity);
  print("velocity, filtered difference", c.filter_velocity);
  print("acceleration, observer (rad/s²)", c.observer_acceleration);
  print("acceleration, differenced twice", c.difference_acceleration);
  // The filter's lag is its first-order time constant, 1/(2π·20 Hz) = 8.0 ms (physics: the test
  // measures that, within the half tick of the difference and a tick of search resolution).
  EXPECT_NEAR(c.filter_velocity.lag_ms, 1000.0 / (2.0 * core::kPi * testing::default_plant().velocity_filter_hz), 1.0);
  // The observer integrates the model's acceleration: it lags by the command path's delay (one
  // tick, and the drive's 0.5 ms lag), not by a filter.
  EXPECT_LE(c.observer_velocity.lag_ms, 1.5);
  EXPECT_LT(c.observer_velocity.noise, c.filter_velocity.noise);
  EXPECT_LT(c.observer_acceleration.noise, c.difference_acceleration.noise);
  EXPECT_LT(c.observer_acceleration.rms, c.difference_acceleration.rms);
}

// The bandwidth's trade: a wider observer follows what the model misses sooner (less error below
// 10 Hz) and passes more of the counts' quantisation (more noise above 10 Hz).
TEST(JointObserver, AWiderBandwidthTradesNoiseForLowFrequencyError) {
  const Comparison narrow = compare(8.0);
  const Comparison wide = compare(40.0);
  print("velocity, observer 40 Hz (rad/s)", wide.observer_velocity);
  EXPECT_GT(wide.observer_velocity.noise, narrow.observer_velocity.noise);
  EXPECT_LT(wide.observer_velocity.slow, narrow.observer_velocity.slow);
}

// The nominal Coulomb friction in the observer's model: at each reversal the friction steps, and
// what the model knows of that step d̂ need not follow with its lag. The plant's friction is half
// as much again as the nominal (and has stiction and a viscous part), so the model still misses
// some, but less: the error below 10 Hz, where the step's lag shows, is lower with it.
TEST(JointObserver, KnowingTheNominalFrictionLowersTheErrorItsStepAtAReversalLeaves) {
  const Comparison with = compare(8.0, true);
  const Comparison without = compare(8.0, false);
  print("velocity, observer without friction", without.observer_velocity);
  print("velocity, observer with friction", with.observer_velocity);
  EXPECT_LT(with.observer_velocity.slow, without.observer_velocity.slow);
  EXPECT_LT(with.observer_velocity.rms, without.observer_velocity.rms);
  EXPECT_LT(with.observer_acceleration.rms, without.observer_acceleration.rms);
}

}  // namespace
}  // namespace exoservo::sim
