#include "exoservo/sim/plant.hpp"

#include <gtest/gtest.h>

#include "exoservo/core/config_node.hpp"
#include "exoservo/core/error.hpp"
#include "exoservo/kinematics/dynamics.hpp"
#include "exoservo/sim/plant_config.hpp"
#include "models.hpp"
#include "random_state.hpp"
#include "sim_defaults.hpp"

namespace exoservo::sim {
namespace {

constexpr double kPlantTick = 0.0005;

using testing::ideal_plant;

Subject subject_s1() { return load_subject(testing::shipped_file("subjects", "s1")); }

TEST(Plant, MuJoCoMassMatrixAndBiasForceEqualTheKinematicsModel) {
  // Same parameters on both sides: the generated MJCF is the robot model.
  const kinematics::RobotModel model = testing::robot_with_subject();
  SimulatedExoskeleton plant(model, ideal_plant(), subject_s1(), kPlantTick, Vector7::Zero(), 1);
  testing::RandomState rnd(71);
  for (int trial = 0; trial < 50; ++trial) {
    const Vector7 q = rnd.configuration(model);
    const Vector7 dq = rnd.vector(2.0);
    plant.set_state(q, dq);
    kinematics::Frames f;
    kinematics::forward_kinematics(model, q, f);
    const core::Matrix7 M = kinematics::mass_matrix(model, f);
    const Vector7 bias = kinematics::coriolis_torque(model, f, dq) + kinematics::gravity_torque(model, f);
    EXPECT_LT((plant.mass_matrix() - M).cwiseAbs().maxCoeff(), 1e-9 * (1 + M.norm()));
    EXPECT_LT((plant.bias_force() - bias).cwiseAbs().maxCoeff(), 1e-9 * (1 + bias.norm()));
  }
}

TEST(Plant, TheGeneratedModelCarriesTheRobotFile) {
  const kinematics::RobotModel model = testing::robot_with_subject();
  const std::string xml = make_mjcf(model, PlantConfig{}, subject_s1(), kPlantTick);
  for (const auto& j : model.joints) {
    EXPECT_NE(xml.find("name=\"" + j.name + "\""), std::string::npos) << j.name;
  }
  EXPECT_NE(xml.find("gravity=\"0 0 9.8100000000000005\""), std::string::npos);
  EXPECT_NE(xml.find("armature=\"4.4100000000000001\""), std::string::npos);
  EXPECT_NE(xml.find("timestep=\"0.00050000000000000001\""), std::string::npos);
}

TEST(Plant, TheCommandActsOneTickLateAndIsHeld) {
  PlantConfig c = ideal_plant();
  c.command_delay_ticks = 1;
  SimulatedExoskeleton plant(testing::robot_with_subject(), c, subject_s1(), kPlantTick, Vector7::Zero(), 1);
  const Vector7 tau = Vector7::Constant(0.7);
  plant.write(tau);
  plant.advance();
  EXPECT_EQ(plant.joint_torque(), Vector7::Zero());  // tick 0 still runs on the previous (zero) command
  plant.advance();                                   // nothing new written: tick 1 applies tick 0's command
  EXPECT_EQ(plant.joint_torque(), tau);
  plant.advance();  // and keeps holding it
  EXPECT_EQ(plant.joint_torque(), tau);
}

TEST(Plant, TheActuatorLagIsFirstOrder) {
  PlantConfig c = ideal_plant();
  c.actuator_time_constant = 0.002;
  SimulatedExoskeleton plant(testing::robot_with_subject(), c, subject_s1(), kPlantTick, Vector7::Zero(), 1);
  for (int n = 1; n <= 8; ++n) {
    plant.write(Vector7::Constant(1.0));
    plant.advance();
    EXPECT_NEAR(plant.joint_torque()[0], 1.0 - std::exp(-n * kPlantTick / 0.002), 1e-12) << n;
  }
}

TEST(Plant, TorqueSaturatesAtTheJointLimit) {
  PlantConfig c = ideal_plant();
  c.torque_saturation = true;
  const kinematics::RobotModel model = testing::robot_with_subject();
  SimulatedExoskeleton plant(model, c, subject_s1(), kPlantTick, Vector7::Zero(), 1);
  plant.write(Vector7::Constant(-1000.0));
  plant.advance();
  for (int j = 0; j < core::kDof; ++j) {
    EXPECT_EQ(plant.joint_torque()[j], -model.joints[static_cast<std::size_t>(j)].limits.max_torque);
  }
}

TEST(Plant, EncodersQuantizeAndVelocityIsAFilteredDifference) {
  PlantConfig c = ideal_plant();
  c.encoder_counts_per_rev = Vector7::Constant(4096);
  c.ideal_velocity = false;
  c.velocity_filter_hz = 20;
  Vector7 q0 = Vector7::Constant(0.3);
  SimulatedExoskeleton plant(testing::robot_with_subject(), c, subject_s1(), kPlantTick, q0, 1);
  for (int k = 0; k < 100; ++k) {
    plant.advance();  // falling under gravity, no torque
    const core::RobotState s = plant.read();
    const Vector7 counts = s.q * 4096 / (2 * core::kPi);
    EXPECT_LT((counts - counts.array().round().matrix()).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_LE((s.q - plant.true_position()).cwiseAbs().maxCoeff(), core::kPi / 4096 + 1e-12);
  }
  // The estimate lags the truth (low-pass) but follows it.
  const core::RobotState s = plant.read();
  EXPECT_GT(plant.true_velocity().norm(), 0.05);
  EXPECT_LT((s.dq - plant.true_velocity()).norm(), 0.5 * plant.true_velocity().norm());
  EXPECT_GT((s.dq - plant.true_velocity()).norm(), 1e-4);
}

TEST(Plant, SpasticityResistsFastExtensionOnly) {
  PlantConfig c = ideal_plant();
  c.spasticity = true;
  const Subject spastic = load_subject(testing::shipped_file("subjects", "s1-spastic"));
  const Subject healthy = subject_s1();
  ASSERT_TRUE(spastic.spasticity.enabled);
  Vector7 q0 = Vector7::Constant(0.3);
  q0[3] = 1.5;
  const auto elbow_velocity_after = [&](const Subject& s, double v0) {
    SimulatedExoskeleton plant(testing::robot_with_subject(), c, s, kPlantTick, q0, 1);
    Vector7 dq0 = Vector7::Zero();
    dq0[3] = v0;
    plant.set_state(q0, dq0);
    for (int k = 0; k < 100; ++k) {
      plant.advance();
    }
    return plant.true_velocity()[3];
  };
  // Extending at 2 rad/s (far above the 30°/s threshold): the spastic elbow is braked.
  EXPECT_GT(elbow_velocity_after(spastic, -2.0), elbow_velocity_after(healthy, -2.0) + 0.05);
  // Flexing: no difference.
  EXPECT_NEAR(elbow_velocity_after(spastic, 2.0), elbow_velocity_after(healthy, 2.0), 1e-12);
}

TEST(TrueModel, LinkMassesArePerturbedWithinTheConfiguredRangeAndBySeed) {
  const kinematics::RobotModel robot = testing::shipped_robot();
  PlantConfig c;
  c.subject_arm = false;
  const kinematics::RobotModel a = make_true_model(robot, subject_s1(), c, 1);
  const kinematics::RobotModel b = make_true_model(robot, subject_s1(), c, 1);
  const kinematics::RobotModel other = make_true_model(robot, subject_s1(), c, 2);
  bool differs = false;
  for (std::size_t i = 0; i < 7; ++i) {
    const double m = robot.joints[i].link.mass;
    EXPECT_EQ(a.joints[i].link.mass, b.joints[i].link.mass);
    EXPECT_LE(std::abs(a.joints[i].link.mass - m), c.mass_perturbation * m + 1e-12);
    EXPECT_LE((a.joints[i].link.com - robot.joints[i].link.com).cwiseAbs().maxCoeff(), c.com_perturbation_m + 1e-12);
    differs = differs || a.joints[i].link.mass != other.joints[i].link.mass;
  }
  EXPECT_TRUE(differs);
  c.subject_arm = true;  // the subject's arm adds 5 % of their body mass
  const kinematics::RobotModel worn = make_true_model(robot, subject_s1(), c, 1);
  double added = 0.0;
  for (std::size_t i = 0; i < 7; ++i) {
    added += worn.joints[i].link.mass - a.joints[i].link.mass;
  }
  EXPECT_NEAR(added, 0.05 * 83.0, 1e-9);
}


TEST(Plant, EachEncoderReadsItsLinkPlusAZeroOffsetDrawnPerSeed) {
  PlantConfig c = ideal_plant();  // exact encoders: what they read is the offset alone
  c.encoder_zero_offset = core::deg_to_rad(0.3);
  const kinematics::RobotModel model = testing::robot_with_subject();
  const Vector7 q0 = Vector7::Constant(0.3);
  SimulatedExoskeleton plant(model, c, subject_s1(), kPlantTick, q0, 1);
  SimulatedExoskeleton same(model, c, subject_s1(), kPlantTick, q0, 1);
  SimulatedExoskeleton other(model, c, subject_s1(), kPlantTick, q0, 2);
  c.encoder_zero_offset = 0.0;
  SimulatedExoskeleton homed(model, c, subject_s1(), kPlantTick, q0, 1);
  const Vector7 offset = plant.encoder_zero_offset();
  EXPECT_LE(offset.cwiseAbs().maxCoeff(), core::deg_to_rad(0.3));
  EXPECT_GT(offset.cwiseAbs().maxCoeff(), core::deg_to_rad(0.05));  // seven draws, not all near zero
  EXPECT_EQ(same.encoder_zero_offset(), offset);
  EXPECT_NE(other.encoder_zero_offset(), offset);
  EXPECT_EQ(homed.encoder_zero_offset(), Vector7::Zero());
  for (int k = 0; k < 200; ++k) {  // falling under gravity: the offset stays, the motion does not see it
    plant.advance();
    homed.advance();
    EXPECT_LT((plant.read().q - plant.true_position() - offset).cwiseAbs().maxCoeff(), 1e-12) << k;
  }
  EXPECT_EQ(plant.true_position(), homed.true_position());
  EXPECT_GT((plant.true_position() - q0).norm(), 1e-3);
}

TEST(TrueModel, TwistErrorsTurnEachAxisWithinTheBoundAndMuJoCoBuildsThem) {
  const kinematics::RobotModel robot = testing::robot_with_subject();  // every link has mass
  PlantConfig c;
  c.subject_arm = false;
  const kinematics::RobotModel straight = make_true_model(robot, subject_s1(), c, 3);
  c.twist_error = core::deg_to_rad(0.2);
  const kinematics::RobotModel twisted = make_true_model(robot, subject_s1(), c, 3);
  double largest = 0.0;
  for (std::size_t i = 0; i < 7; ++i) {
    const double error = twisted.joints[i].dh.alpha - robot.joints[i].dh.alpha;
    EXPECT_LE(std::abs(error), c.twist_error + 1e-15) << i;
    largest = std::max(largest, std::abs(error));
    EXPECT_EQ(twisted.joints[i].link.mass, straight.joints[i].link.mass) << "the masses are drawn as before";
    EXPECT_EQ(twisted.joints[i].dh.d, straight.joints[i].dh.d);
  }
  EXPECT_GT(largest, core::deg_to_rad(0.02));
  // The plant is built with the twisted axes: MuJoCo's inertia and bias force are the twisted
  // model's, not the drawing's (by more than the check's tolerance).
  SimulatedExoskeleton plant(twisted, ideal_plant(), subject_s1(), kPlantTick, Vector7::Zero(), 1);
  testing::RandomState rnd(72);
  for (int trial = 0; trial < 10; ++trial) {
    const Vector7 q = rnd.configuration(twisted);
    const Vector7 dq = rnd.vector(2.0);
    plant.set_state(q, dq);
    kinematics::Frames f;
    kinematics::forward_kinematics(twisted, q, f);
    const Vector7 bias = kinematics::coriolis_torque(twisted, f, dq) + kinematics::gravity_torque(twisted, f);
    EXPECT_LT((plant.bias_force() - bias).cwiseAbs().maxCoeff(), 1e-9 * (1 + bias.norm()));
    kinematics::forward_kinematics(straight, q, f);
    const Vector7 drawing = kinematics::coriolis_torque(straight, f, dq) + kinematics::gravity_torque(straight, f);
    EXPECT_GT((plant.bias_force() - drawing).cwiseAbs().maxCoeff(), 1e-6);
  }
}

TEST(PlantConfig, TheLessFriendlyPlantReadsFromTheSessionFileAndIsOffWhereItIsAbsent) {
  const core::ConfigNode file = core::ConfigNode::load_file(testing::shipped_file("sim", "default"));
  const PlantConfig shipped = parse_plant_config(file.at("plant"));
  const PlantConfig tests = testing::default_plant();
  EXPECT_DOUBLE_EQ(shipped.encoder_zero_offset, tests.encoder_zero_offset);
  EXPECT_DOUBLE_EQ(shipped.twist_error, tests.twist_error);
  EXPECT_EQ(shipped.cuff, tests.cuff);
  EXPECT_DOUBLE_EQ(shipped.cuff_mass_kg, tests.cuff_mass_kg);
  EXPECT_DOUBLE_EQ(shipped.cuff_stiffness_n_per_m, tests.cuff_stiffness_n_per_m);
  EXPECT_DOUBLE_EQ(shipped.cuff_damping_ratio, tests.cuff_damping_ratio);
  EXPECT_EQ(shipped.transmission, tests.transmission);
  EXPECT_EQ(shipped.transmission_stiffness, tests.transmission_stiffness);
  EXPECT_DOUBLE_EQ(shipped.transmission_lost_motion, tests.transmission_lost_motion);
  EXPECT_DOUBLE_EQ(shipped.transmission_damping_ratio, tests.transmission_damping_ratio);
  // The shipped file has the less friendly plant on (issue 14, item 7).
  EXPECT_DOUBLE_EQ(shipped.encoder_zero_offset, core::deg_to_rad(0.3));
  EXPECT_DOUBLE_EQ(shipped.twist_error, core::deg_to_rad(0.2));
  EXPECT_TRUE(shipped.cuff);
  EXPECT_DOUBLE_EQ(shipped.cuff_stiffness_n_per_m, 3000.0);
  EXPECT_TRUE(shipped.transmission);
  EXPECT_NEAR(shipped.transmission_stiffness[0], 31900.0, 1e-9);

  const std::string base = R"(
full_inertia: true
mass_perturbation: 0.1
com_perturbation_m: 0.01
subject_arm: true
friction: {coulomb_nm: [1, 1, 1, 1, 1, 1, 1], viscous_nms_per_rad: [0, 0, 0, 0, 0, 0, 0]}
torque_saturation: true
command_delay_ticks: 1
actuator_time_constant_s: 0.0005
human_passive: true
spasticity: true
disturbance: {enabled: false, std_nm: [0, 0, 0, 0, 0, 0, 0], bandwidth_hz: 2}
end_stop_margin_deg: 5
)";
  const PlantConfig older =
      parse_plant_config(core::ConfigNode::parse(base + "encoder: {counts_per_rev: [0, 0, 0, 0, 0, 0, 0], "
                                                        "velocity_filter_hz: 20}\n",
                                                 "older.yaml"));
  EXPECT_EQ(older.encoder_zero_offset, 0.0);
  EXPECT_EQ(older.twist_error, 0.0);
  EXPECT_FALSE(older.cuff);
  EXPECT_FALSE(older.transmission);
  const std::string encoder = "encoder: {counts_per_rev: [0, 0, 0, 0, 0, 0, 0], velocity_filter_hz: 20}\n";
  const auto message = [&](const std::string& extra) {
    try {
      parse_plant_config(core::ConfigNode::parse(base + extra, "bad.yaml"));
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message(encoder + "dh_twist_error_deg: 9\n").find("dh_twist_error_deg"), std::string::npos);
  EXPECT_NE(message("encoder: {counts_per_rev: [0, 0, 0, 0, 0, 0, 0], velocity_filter_hz: 20, zero_offset_deg: -1}\n")
                .find("zero_offset_deg"),
            std::string::npos);
  EXPECT_NE(message(encoder + "cuff: {enabled: true, mass_kg: 0.15, stiffness_n_per_m: 3000}\n").find("damping_ratio"),
            std::string::npos);
  EXPECT_NE(message(encoder + "cuff: {enabled: true, mass_kg: 0.15, stiffness_n_per_m: 3000, damping_ratio: 0.3, "
                              "preload: 1}\n")
                .find("preload"),
            std::string::npos);
  const std::string drives = "transmission: {enabled: true, stiffness_nm_per_rad: [1e4, 1e4, 1e4, 1e4, 1e4, 1e4, 1e4], ";
  EXPECT_NE(message(encoder + drives + "lost_motion_arcmin: -1, damping_ratio: 0.05}\n").find("lost_motion_arcmin"),
            std::string::npos);
  EXPECT_NE(message(encoder + drives + "lost_motion_arcmin: 1}\n").find("damping_ratio"), std::string::npos);
  EXPECT_NE(message(encoder + "transmission: {enabled: true, stiffness_nm_per_rad: [1e4, 1e4, 1e4, 1e4, 1e4, 1e4, 0], "
                              "lost_motion_arcmin: 1, damping_ratio: 0.05}\n")
                .find("stiffness_nm_per_rad"),
            std::string::npos);
  const PlantConfig compliant =
      parse_plant_config(core::ConfigNode::parse(base + encoder + drives + "lost_motion_arcmin: 1, damping_ratio: 0.05}\n",
                                                 "compliant.yaml"));
  EXPECT_TRUE(compliant.transmission);
  EXPECT_NEAR(compliant.transmission_lost_motion, 2.9089e-4, 1e-8);  // 1 arcmin in rad
}

// A robot that powers up braked (robot-server does, at t = 0) is braked from its first step, though
// "at once" dates the request before the plant's time began.
TEST(Plant, BrakedAtOnceAtPowerUpItHoldsFromTheFirstStep) {
  const core::Vector7 q0 = (core::Vector7() << 30, 30, 0, 90, 0, -5, 0).finished() * (core::kPi / 180.0);
  SimulatedExoskeleton plant(testing::robot_with_subject(), ideal_plant(), subject_s1(), kPlantTick, q0, 1);
  plant.set_brake(true, true);
  plant.advance();
  EXPECT_TRUE(plant.brake_engaged());
  for (int k = 0; k < 400; ++k) {
    plant.advance();
  }
  EXPECT_LT((plant.true_position() - q0).cwiseAbs().maxCoeff(), core::deg_to_rad(0.5));
}

TEST(Plant, TheBrakesEngageAfterTheirDelayAndHoldTheArmWithoutASensor) {
  // The arm raised (the reaching exercise's rest), no motor torque: it falls, unless braked.
  const core::Vector7 q0 = (core::Vector7() << 30, 30, 0, 90, 0, -5, 0).finished() * (core::kPi / 180.0);
  const kinematics::RobotModel model = testing::robot_with_subject();
  const PlantConfig c = ideal_plant();
  const auto run_for = [](SimulatedExoskeleton& plant, double seconds) {
    for (int k = 0; k < static_cast<int>(std::lround(seconds / kPlantTick)); ++k) {
      plant.write(Vector7::Zero());
      plant.advance();
    }
  };
  SimulatedExoskeleton free_arm(model, c, subject_s1(), kPlantTick, q0, 1);
  run_for(free_arm, 0.2);
  EXPECT_GT((free_arm.true_position() - q0).cwiseAbs().maxCoeff(), core::deg_to_rad(1.0));

  SimulatedExoskeleton braked(model, c, subject_s1(), kPlantTick, q0, 1);
  braked.set_brake(true);
  run_for(braked, c.brake_engage_s - kPlantTick);
  EXPECT_FALSE(braked.brake_engaged());  // a spring-applied brake takes its time
  run_for(braked, 2 * kPlantTick);
  ASSERT_TRUE(braked.brake_engaged());
  const Vector7 engaged_at = braked.true_position();
  EXPECT_GT((engaged_at - q0).cwiseAbs().maxCoeff(), 0.0);  // the arm fell while it engaged
  run_for(braked, 1.0);
  // Held: the arm's weight is within the drives' ratings, the brake holds twice them; what moves
  // is the constraint's own compliance (MuJoCo's hardest), a fraction of a degree.
  EXPECT_LT((braked.true_position() - engaged_at).cwiseAbs().maxCoeff(), core::deg_to_rad(0.5));
  EXPECT_LT(braked.true_velocity().cwiseAbs().maxCoeff(), core::deg_to_rad(0.1));

  braked.set_brake(false);  // released at once: it falls again
  EXPECT_FALSE(braked.brake_engaged());
  const Vector7 released_at = braked.true_position();
  run_for(braked, 0.2);
  EXPECT_GT((braked.true_position() - released_at).cwiseAbs().maxCoeff(), core::deg_to_rad(1.0));
}

}  // namespace
}  // namespace exoservo::sim
