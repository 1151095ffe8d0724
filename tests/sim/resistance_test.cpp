// The resistance estimate ρ (control/resistance_monitor.hpp) against MuJoCo: on a plant that is the
// nominal model but for the subject's passive joints, ρ must be the torque those joints resist
// with, which MuJoCo applies as joint springs and dampers and the estimate never sees.
#include "exoservo/control/resistance_monitor.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "exoservo/kinematics/dynamics.hpp"
#include "exoservo/sim/plant.hpp"
#include "exoservo/sim/subject.hpp"
#include "models.hpp"
#include "sim_defaults.hpp"

namespace exoservo::sim {
namespace {

constexpr double kTick = 0.0005;  // s

TEST(Resistance, TheEstimateIsThePassiveTorqueMuJoCoAppliesOnAPlantThatIsTheModel) {
  PlantConfig c = testing::ideal_plant();  // every difference off but the subject's passive joints
  c.human_passive = true;
  const Subject subject = load_subject(testing::shipped_file("subjects", "s1-spastic"));  // the stiffest
  const kinematics::RobotModel model = testing::robot_with_subject();
  Vector7 q0;
  q0 << 0.5, 0.8, 0.0, 1.2, 0.0, 0.0, 0.0;
  SimulatedExoskeleton plant(model, c, subject, kTick, q0, 1);
  control::ResistanceLimits limits;
  control::ResistanceMonitor monitor(limits);

  // A slow PD motion of the shoulder and the elbow over ±0.4 rad; the passive torque follows it.
  const double w = 2.0 * core::kPi * 0.25;
  const double a = 1.0 - std::exp(-kTick * 2.0 * core::kPi * limits.cutoff_hz);
  Vector7 expected = Vector7::Zero();  // the passive torque through the estimate's low-pass
  double worst = 0.0, peak = 0.0;
  kinematics::Frames f;
  for (int k = 0; k < 8000; ++k) {
    core::RobotState s = plant.read();
    monitor.update(model, s);
    const Vector7 q = plant.true_position();
    const Vector7 dq = plant.true_velocity();
    // What the arm's passive joints resist with (MuJoCo: −K (q − q_n) − D q̇); ρ is its opposite.
    const Vector7 passive = subject.passive_stiffness.cwiseProduct(q - subject.passive_neutral) +
                            subject.passive_damping.cwiseProduct(dq);
    expected = k == 0 ? passive : Vector7(expected + a * (passive - expected));
    if (k > 2000) {  // past the filters. start
      worst = std::max(worst, (monitor.estimate() - expected).cwiseAbs().maxCoeff());
      peak = std::max(peak, expected.cwiseAbs().maxCoeff());
    }
    Vector7 q_ref = q0;
    q_ref[1] += 0.4 * std::sin(w * s.t);
    q_ref[3] += 0.4 * std::sin(w * s.t);
    kinematics::forward_kinematics(model, q, f);
    plant.write(kinematics::gravity_torque(model, f) + 40.0 * (q_ref - q) - 4.0 * dq);
    plant.advance();
  }
  ASSERT_GT(peak, 1.0);  // the passive joints do resist (N·m)
  // The estimate low-passes τ and the motion apart, the comparison their difference: the two
  // differ by the filter's phase, ωT ≈ 0.08, on the torques that vary with the motion (here of
  // the passive torque's size); measured: 3 % of the peak.
  EXPECT_LT(worst, 0.1 * peak) << "peak " << peak;
}

}  // namespace
}  // namespace exoservo::sim
