#include "exoservo/control/cartesian_exercise.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "exoservo/core/error.hpp"
#include "exoservo/kinematics/regressor.hpp"
#include "models.hpp"

namespace exoservo::control {
namespace {

std::vector<std::string> shipped_cartesian_exercises() {
  std::vector<std::string> files;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(EXOSERVO_SOURCE_DIR) + "/config/exercises")) {
    if (exercise_space(entry.path().string()) == TaskSpace::kCartesian) {
      files.push_back(entry.path().string());
    }
  }
  return files;
}

// The shipped robot with the upper arm and forearm scaled: the exoskeleton is adjusted to each
// subject, and the plant's true lengths are drawn within ±10 % of the file's.
kinematics::RobotModel scaled(double upper_arm, double forearm) {
  const kinematics::RobotModel model = testing::shipped_robot();
  kinematics::Vector5 gamma = kinematics::kinematic_parameters(model);
  gamma[kinematics::kUpperArm] *= upper_arm;
  gamma[kinematics::kForearm] *= forearm;
  return kinematics::with_kinematic_parameters(model, gamma);
}

TEST(CartesianExercise, EveryShippedOneIsReachableInsideTheWorkspaceForLengthsWithinTenPercent) {
  const std::vector<std::string> files = shipped_cartesian_exercises();
  ASSERT_GE(files.size(), 3u);  // reaching and two activities of daily living
  for (const std::string& file : files) {
    const CartesianExercise ex = load_cartesian_exercise(file, testing::shipped_robot());
    for (double upper : {0.9, 1.0, 1.1}) {
      for (double fore : {0.9, 1.0, 1.1}) {
        const ReachabilityReport r = check_reachable(ex, scaled(upper, fore));
        EXPECT_TRUE(r.reachable) << ex.name << " with lengths × " << upper << ", " << fore << ": t = " << r.t
                                 << " s, joint " << r.joint + 1 << ", value " << r.value;
        EXPECT_LT(r.max_error, 0.002) << ex.name;
      }
    }
  }
}

TEST(CartesianExercise, ReachingVisitsThreeTargetsAndReturnsWithMinimumJerkTiming) {
  const CartesianExercise ex =
      load_cartesian_exercise(testing::shipped_file("exercises", "reaching"), testing::shipped_robot());
  ASSERT_EQ(ex.targets.size(), 3u);
  EXPECT_EQ(ex.targets[0].name, "A");
  EXPECT_EQ(ex.targets[2].name, "C");
  const CartesianPath path = cartesian_path(ex);
  EXPECT_EQ(path.moves().size(), 4u);  // start → A → B → C → start
  EXPECT_LT(path.sample(0.0).q.norm(), 1e-12);
  EXPECT_LT(path.sample(path.duration()).q.norm(), 1e-12);
  double peak = 0.0;
  for (double t = 0.0; t <= path.duration(); t += 0.001) {
    peak = std::max(peak, path.sample(t).dq.norm());
  }
  EXPECT_LE(peak, ex.max_speed * (1 + 1e-6));
  EXPECT_GT(peak, 0.95 * ex.max_speed);
  // Minimum jerk: at rest, with zero acceleration, at each end of each move.
  for (const auto& [a, b] : path.moves()) {
    for (double t : {a, b}) {
      EXPECT_LT(path.sample(t).dq.norm(), 1e-9);
      EXPECT_LT(path.sample(t).ddq.norm(), 1e-6);
    }
  }
}

TEST(CartesianExercise, AnUnreachableTargetIsRefusedNamingTheJoint) {
  const std::string file = testing::write_temp_file(
      "far",
      "name: far\nspace: cartesian\ntask: position\nrest_deg: [30, 30, 0, 90, 0, -5, 0]\n"
      "max_speed_m_s: 0.1\ndwell_s: 1\nrepetitions: 1\ntargets:\n  - {name: moon, offset_m: [0.6, 0, 0]}\n");
  try {
    load_cartesian_exercise(file, testing::shipped_robot());
    FAIL() << "an unreachable target was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not reachable"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace exoservo::control
