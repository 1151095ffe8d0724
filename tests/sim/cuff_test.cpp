// The tags' compliant cuff against the closed-form mass-spring-damper: its static sag, its ringing
// frequency and decay, and a stiffness the tick cannot resolve.
#include "exoservo/sim/cuff.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "exoservo/core/error.hpp"
#include "exoservo/sim/simulated_world.hpp"
#include "exoservo/vision/camera_file.hpp"
#include "kdl_reference.hpp"
#include "models.hpp"
#include "sim_defaults.hpp"

namespace exoservo::sim {
namespace {

constexpr double kCuffTick = 0.0005;
const core::Vector3 kDownward(0.0, 0.0, 9.81);

TEST(CompliantCuff, AtRestItSagsByItsWeightOverItsStiffnessAndHangsItsWeightOnTheHand) {
  const CuffParameters p{0.15, 3000.0, 0.3};
  CompliantCuff cuff(p, kCuffTick);
  const core::Vector3 hand(0.3, 0.2, 0.1);
  cuff.reset(hand, kDownward);
  for (int k = 0; k < 4000; ++k) {
    cuff.advance(hand, core::Vector3::Zero(), kDownward);
  }
  EXPECT_LT((cuff.position() - hand - p.mass_kg * kDownward / p.stiffness_n_per_m).norm(), 1e-12);
  EXPECT_NEAR(p.mass_kg * 9.81 / 3000.0, 0.49e-3, 0.01e-3);  // half a millimetre
  EXPECT_LT((cuff.force_on_hand(hand, core::Vector3::Zero()) - p.mass_kg * kDownward).norm(), 1e-9);
}

TEST(CompliantCuff, ItRingsAtItsDampedNaturalFrequencyAndDecaysAtItsDampingRatio) {
  const CuffParameters p{0.15, 3000.0, 0.3};
  CompliantCuff cuff(p, kCuffTick);
  cuff.reset(core::Vector3::Zero(), core::Vector3::Zero());
  const core::Vector3 hand(0.001, 0.0, 0.0);  // the hand jumps 1 mm: a free response about it
  std::vector<double> crossings;
  std::vector<double> peaks;
  double previous = cuff.position().x() - hand.x();
  double peak = 0.0;
  for (int k = 1; k < 2000; ++k) {
    cuff.advance(hand, core::Vector3::Zero(), core::Vector3::Zero());
    const double e = cuff.position().x() - hand.x();
    if ((previous < 0.0) != (e < 0.0)) {
      crossings.push_back((k - 1 + previous / (previous - e)) * kCuffTick);  // linear interpolation
      peaks.push_back(std::abs(peak));
      peak = 0.0;
    }
    if (std::abs(e) > std::abs(peak)) {
      peak = e;
    }
    previous = e;
  }
  ASSERT_GE(crossings.size(), 6u);
  const double omega = std::sqrt(p.stiffness_n_per_m / p.mass_kg);
  const double damped_period = 2.0 * core::kPi / (omega * std::sqrt(1.0 - p.damping_ratio * p.damping_ratio));
  const double measured_period = 2.0 * (crossings[5] - crossings[0]) / 5.0;
  // Semi-implicit Euler's frequency error is of order (ω dt)²/24, 0.02 % here; the interpolated
  // crossings add a few tenths of a per cent.
  EXPECT_NEAR(measured_period / damped_period, 1.0, 0.01);
  // Successive half-wave peaks fall by exp(−ζπ/√(1−ζ²)); the explicit damping term's error is of
  // order ζ ω dt, 2 % here.
  const double ratio = peaks[2] / peaks[1];
  const double expected = std::exp(-p.damping_ratio * core::kPi / std::sqrt(1.0 - p.damping_ratio * p.damping_ratio));
  EXPECT_NEAR(ratio / expected, 1.0, 0.05);
}

TEST(CompliantCuff, AStiffnessTheTickCannotResolveIsRefusedNamingTheField) {
  try {
    CompliantCuff cuff(CuffParameters{0.01, 1e6, 0.3}, kCuffTick);
    FAIL() << "a 1.6 kHz cuff was accepted at 2 kHz";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("plant.cuff"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(CompliantCuff(CuffParameters{0.15, 4500.0, 0.3}, kCuffTick));  // the stiffest interface measured
}

// In the world: the arm braked still, the cuff hangs at rest, so the camera (ideal, noiseless) sees
// the tags m g / k below the hand, and the arm carries the cuff's weight, Jᵀ m g at the tool point
// (J from Orocos KDL). A flipped pull, a dropped one or the camera handed the hand's own pose fails.
TEST(CompliantCuff, InTheWorldTheCameraSeesTheCuffAndTheArmCarriesItsWeight) {
  const kinematics::RobotModel model = testing::robot_with_subject();
  PlantConfig plant = testing::ideal_plant();
  plant.cuff = true;
  const CuffParameters cuff{plant.cuff_mass_kg, plant.cuff_stiffness_n_per_m, plant.cuff_damping_ratio};
  const core::Vector7 q0 = (core::Vector7() << 30, 30, 0, 90, 0, -5, 0).finished() * (core::kPi / 180.0);
  CameraRigConfig camera;
  camera.mode = CameraMode::kIdeal;
  camera.camera = vision::load_camera(testing::shipped_file("cameras", "kinect-v1"));
  camera.bundle = vision::load_bundle(testing::shipped_file("bundles", "hand-cuff"));
  camera.simulated.drop_probability = 0.0;
  camera.simulated.ideal_position_std_m = 0.0;
  camera.simulated.ideal_rotation_std_deg = 0.0;
  camera.T_base_cam = vision::look_at(core::Vector3(0.45, 0.25, -0.55), core::Vector3(0.30, 0.17, 0.40), core::Vector3::UnitX());
  WorldTruth truth;
  truth.model = model;
  truth.T_cam_base = camera.T_base_cam.inverse();
  const core::Isometry3 T_cam_base = truth.T_cam_base;
  SimulatedWorld world(truth, plant, load_subject(testing::shipped_file("subjects", "s1")), kCuffTick, q0, camera,
                       camera.camera, 1.0, 1, 1000);
  world.plant().set_brake(true, true);
  control::TickRecord done;
  done.q_ref = q0;
  core::PoseMeasurement m;
  int measured = 0;
  for (int k = 0; k < 1000; ++k) {
    done.t = k * kCuffTick;
    ASSERT_TRUE(world.await_next_tick(done));
    while (world.mailbox().take(m)) {
      ++measured;
      kinematics::Frames f;
      kinematics::forward_kinematics(model, world.plant().true_position(), f);  // braked: where it was
      const core::Vector3 tags = f.T_base_tool.translation() + cuff.mass_kg * model.gravity / cuff.stiffness_n_per_m;
      EXPECT_LT((m.T_cam_tag.translation() - T_cam_base * tags).norm(), 1e-6)
          << k << " moved " << (world.plant().true_position() - q0).norm() << " brake " << world.plant().brake_engaged();
      EXPECT_GT((m.T_cam_tag.translation() - T_cam_base * f.T_base_tool.translation()).norm(), 0.4e-3);
    }
  }
  EXPECT_GE(measured, 12);  // 30 Hz, 75 ms late, over 0.5 s
  testing::KdlReference kdl(model);
  const core::Vector7 weight = kdl.jacobian(world.plant().true_position()).topRows<3>().transpose() *
                               (cuff.mass_kg * model.gravity);
  EXPECT_GT(weight.norm(), 0.1);
  EXPECT_LT((world.plant().applied_torque() - weight).norm(), 1e-6 * (1.0 + weight.norm()));
}

}  // namespace
}  // namespace exoservo::sim
