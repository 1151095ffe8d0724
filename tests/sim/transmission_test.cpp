// The harmonic drives (sim/transmission.hpp) against the physics they stand for: the spring law
// beyond the lost motion, the friction and the brakes on the motor side, an equilibrium MuJoCo's
// own bias force agrees with, the encoders on the motor side, and the two-mass ringing frequency
// bounded by MuJoCo's joint-space inertia.
#include "exoservo/sim/transmission.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "exoservo/core/error.hpp"
#include "exoservo/sim/plant.hpp"
#include "models.hpp"
#include "sim_defaults.hpp"

namespace exoservo::sim {
namespace {

using core::Vector7;

constexpr double kTick = 0.0005;
const Vector7 kStiffness = (Vector7() << 31900, 31900, 10000, 10000, 5600, 2700, 2700).finished();  // shipped
const Vector7 kPosture = (Vector7() << 30, 30, 0, 90, 0, -5, 0).finished() * (core::kPi / 180.0);

Subject subject_s1() { return load_subject(testing::shipped_file("subjects", "s1")); }

PlantConfig compliant_plant(double lost_motion) {
  PlantConfig c = testing::ideal_plant();
  c.transmission = true;
  c.transmission_stiffness = kStiffness;
  c.transmission_lost_motion = lost_motion;
  c.transmission_damping_ratio = 0.0;
  return c;
}

TEST(HarmonicDrives, TheyPassNothingInsideTheirLostMotionAndTheSpringBeyondIt) {
  TransmissionParameters p;
  p.rotor_inertia = Vector7::Constant(0.1);
  p.stiffness = kStiffness;
  p.lost_motion = core::deg_to_rad(1.0 / 60.0);
  HarmonicDrives drives(p, Vector7::Constant(0.5), kTick);
  const Vector7 load = (Vector7() << 20, -20, 5, -5, 1, 0, -0.5).finished();
  drives.reset(kPosture, Vector7::Zero(), load);
  // Wound to hold the load: it passes the load.
  EXPECT_LT((drives.torque_on_link(kPosture, Vector7::Zero()) - load).cwiseAbs().maxCoeff(), 1e-9);
  const double half_band = 0.5 * p.lost_motion;
  for (int j = 0; j < core::kDof; ++j) {
    // The link moved to the rotor's side of the band's edge, by a quarter of the band: nothing.
    const double theta = drives.rotor_position()[j];
    Vector7 q = kPosture;
    q[j] = theta - (load[j] >= 0.0 ? 0.25 : -0.25) * half_band;
    EXPECT_EQ(drives.torque_on_link(q, Vector7::Zero())[j], 0.0) << j;
    // A microradian beyond the band's edge: K × 1 µrad, the sign of the twist.
    q[j] = theta - half_band - 1e-6;
    EXPECT_NEAR(drives.torque_on_link(q, Vector7::Zero())[j], kStiffness[j] * 1e-6, 1e-9) << j;
    q[j] = theta + half_band + 1e-6;
    EXPECT_NEAR(drives.torque_on_link(q, Vector7::Zero())[j], -kStiffness[j] * 1e-6, 1e-9) << j;
  }
}

TEST(HarmonicDrives, ADriveTooStiffForTheTickOrWithoutARotorIsRefusedByName) {
  TransmissionParameters p;
  p.rotor_inertia = Vector7::Constant(0.1);
  p.stiffness = kStiffness;
  p.stiffness[6] = 1e7;
  const auto message = [&] {
    try {
      HarmonicDrives drives(p, Vector7::Constant(0.5), kTick);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message().find("stiffness_nm_per_rad: joint 7"), std::string::npos) << message();
  p.stiffness = kStiffness;
  p.rotor_inertia[2] = 0.0;
  EXPECT_NE(message().find("joint 3 has no rotor inertia"), std::string::npos) << message();
}

// The drive's friction is on the motor side: a motor torque below it leaves the rotor at rest (it
// sticks); above it, the rotor accelerates at (τ − F_c) / J, the closed form of a constant force.
TEST(HarmonicDrives, TheirFrictionHoldsARotorItCanStopAndTakesItsShareFromOneItCannot) {
  TransmissionParameters p;
  p.rotor_inertia = Vector7::Constant(0.5);
  p.stiffness = kStiffness;
  p.coulomb = Vector7::Constant(1.0);
  HarmonicDrives drives(p, Vector7::Constant(0.5), kTick);
  drives.reset(kPosture, Vector7::Zero(), Vector7::Zero());
  const Vector7 start = drives.rotor_position();
  for (int k = 0; k < 100; ++k) {
    drives.advance(Vector7::Constant(0.9), Vector7::Zero());
  }
  EXPECT_EQ(drives.rotor_position(), start);
  for (int k = 0; k < 100; ++k) {
    drives.advance(Vector7::Constant(1.5), Vector7::Zero());
  }
  const double rate = 100 * kTick * (1.5 - 1.0) / 0.5;
  EXPECT_LT((drives.rotor_velocity() - Vector7::Constant(rate)).cwiseAbs().maxCoeff(), 1e-12);
  // The brakes hold what the drive's friction could not.
  drives.engage_brakes(Vector7::Constant(80.0));
  drives.advance(Vector7::Constant(1.5), Vector7::Zero());
  EXPECT_EQ(drives.rotor_velocity(), Vector7::Zero());
  const Vector7 braked = drives.rotor_position();
  for (int k = 0; k < 100; ++k) {
    drives.advance(Vector7::Constant(40.0), Vector7::Zero());
  }
  EXPECT_EQ(drives.rotor_position(), braked);
  drives.release_brakes();
  drives.advance(Vector7::Constant(1.5), Vector7::Zero());
  EXPECT_GT(drives.rotor_velocity().minCoeff(), 0.0);
}

// The plant built on them: at rest where the motors push what holds the arm, the links stay put
// (the springs' wind is the one MuJoCo's gravity needs), and the encoders read the rotors, the
// links' angle plus the wind and half the lost motion.
TEST(Plant, ThroughCompliantDrivesTheEncodersReadTheRotorsWoundByTheLoadTheLinksCarry) {
  const double lost_motion = core::deg_to_rad(1.0 / 60.0);
  const kinematics::RobotModel model = testing::robot_with_subject();
  SimulatedExoskeleton plant(model, compliant_plant(lost_motion), subject_s1(), kTick, kPosture, 1);
  const Vector7 hold = plant.bias_force();  // gravity at rest; no passive joints in the ideal plant
  ASSERT_GT(hold.cwiseAbs().maxCoeff(), 5.0);
  for (int k = 0; k < 2000; ++k) {
    plant.write(hold);
    plant.advance();
  }
  EXPECT_LT((plant.true_position() - kPosture).cwiseAbs().maxCoeff(), 1e-7);
  const Vector7 expected = hold.cwiseQuotient(kStiffness) +
                           0.5 * lost_motion * hold.unaryExpr([](double t) { return t > 0.0 ? 1.0 : -1.0; });
  const Vector7 read = plant.read().q - plant.true_position();
  for (int j = 0; j < core::kDof; ++j) {
    if (std::abs(hold[j]) > 1e-3) {
      EXPECT_NEAR(read[j], expected[j], 1e-3 * std::abs(expected[j])) << j;
    }
  }
  // At the shoulder the link sags by more than the lost motion: the load, not the play, dominates.
  EXPECT_GT(std::abs(read[1]), 2.0 * lost_motion);
}

// The brakes sit on the motor shafts: the arm, held by its motors, then braked while they let go,
// hangs on the drives' springs. Once the brakes have stopped the rotors the encoders do not move at
// all, and the links settle (the drives' damping) and do not creep.
TEST(Plant, BrakedThroughCompliantDrivesTheArmHangsOnTheSpringsAndTheEncodersStandStill) {
  PlantConfig c = compliant_plant(core::deg_to_rad(1.0 / 60.0));
  c.transmission_damping_ratio = 0.05;  // shipped
  const kinematics::RobotModel model = testing::robot_with_subject();
  SimulatedExoskeleton plant(model, c, subject_s1(), kTick, kPosture, 1);
  const Vector7 hold = plant.bias_force();
  plant.set_brake(true);  // engages after PlantConfig::brake_engage_s, 20 ms
  Vector7 encoders_engaged = Vector7::Zero();
  Vector7 links_half_way = Vector7::Zero();
  for (int k = 0; k < 4000; ++k) {  // 2 s
    plant.write(k < 20 ? hold : Vector7::Zero());  // the motors let go 10 ms after the request
    plant.advance();
    if (k == 40) {
      ASSERT_TRUE(plant.brake_engaged());
    }
    if (k == 200) {  // the brakes stop a moving rotor at their torque over its inertia: within 0.1 s
      encoders_engaged = plant.read().q;
    }
    if (k > 200) {
      ASSERT_EQ(plant.read().q, encoders_engaged) << k;
    }
    if (k == 2000) {
      links_half_way = plant.true_position();
    }
  }
  // No creep: a link with no load on its drive may rattle inside the lost motion (this plant has no
  // bearing friction to damp it), but none moves further.
  EXPECT_LT((plant.true_position() - links_half_way).cwiseAbs().maxCoeff(), c.transmission_lost_motion);
  // Hanging on the springs: the links below the held rotors by each load over its stiffness, and
  // the lost motion (the fall during the 10 ms before the brake held is below a tenth of a degree).
  EXPECT_LT((plant.true_position() - kPosture).cwiseAbs().maxCoeff(), core::deg_to_rad(0.1));
  EXPECT_GT((plant.read().q - plant.true_position()).cwiseAbs().maxCoeff(), 0.5 * hold[1] / kStiffness[1]);
}

// With gravity off and no friction, a torque step on one joint rings its rotor against its link at
// ω² = K (1/J_rotor + 1/J_link). The link's inertia J_link lies between MuJoCo's M_jj (the other
// joints held) and 1 / (M⁻¹)_jj (the other joints free); semi-implicit Euler raises the frequency
// by (ω dt)² / 24.
TEST(Plant, ACompliantDriveRingsAtItsTwoMassFrequency) {
  kinematics::RobotModel model = testing::robot_with_subject();
  model.gravity.setZero();
  // The forearm's roll (joint 5: the fastest, nearest the tick's limit) and the last joint.
  for (const int j : {4, 6}) {
    SimulatedExoskeleton plant(model, compliant_plant(0.0), subject_s1(), kTick, kPosture, 1);
    const core::Matrix7 M = plant.mass_matrix();
    const double rotor = model.joints[static_cast<std::size_t>(j)].armature;
    const auto omega = [&](double link) { return std::sqrt(kStiffness[j] * (1.0 / rotor + 1.0 / link)); };
    const double slowest = omega(M(j, j));
    const double fastest = omega(1.0 / M.inverse()(j, j));
    Vector7 step = Vector7::Zero();
    step[j] = 0.05;
    std::vector<double> minima;  // the twist's troughs (it starts at one): t = 2π k / ω
    std::vector<double> twist;
    for (int k = 0; k < 400; ++k) {
      plant.write(step);
      plant.advance();
      twist.push_back(plant.read().q[j] - plant.true_position()[j]);
    }
    for (std::size_t k = 1; k + 1 < twist.size(); ++k) {
      if (twist[k] < twist[k - 1] && twist[k] <= twist[k + 1]) {
        // Parabola through the three samples: the trough between ticks.
        const double a = twist[k - 1] - 2.0 * twist[k] + twist[k + 1];
        const double shift = a > 0.0 ? 0.5 * (twist[k - 1] - twist[k + 1]) / a : 0.0;
        minima.push_back((static_cast<double>(k) + 1.0 + shift) * kTick);
      }
    }
    ASSERT_GE(minima.size(), 10u) << "joint " << j + 1;
    const double period = (minima.back() - minima.front()) / static_cast<double>(minima.size() - 1);
    const double measured = 2.0 * core::kPi / period;
    const double discretisation = 1.0 + fastest * fastest * kTick * kTick / 24.0;
    EXPECT_GT(measured, 0.99 * slowest) << "joint " << j + 1 << ": " << slowest << " " << fastest;
    EXPECT_LT(measured, 1.01 * fastest * discretisation) << "joint " << j + 1 << ": " << slowest << " " << fastest;
  }
}

}  // namespace
}  // namespace exoservo::sim
