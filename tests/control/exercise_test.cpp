#include "exoservo/control/exercise.hpp"
#include "exoservo/control/cartesian_exercise.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "exoservo/core/error.hpp"
#include "models.hpp"

namespace exoservo::control {
namespace {

using core::deg_to_rad;
using core::rad_to_deg;

std::string message_of(const std::string& path, const kinematics::RobotModel& model) {
  try {
    load_exercise(path, model);
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << path << " was accepted";
  return "";
}

const char* const kValid =
    "name: test\nspace: joint\nprofile: cubic\nmax_velocity_deg_s: 30\nrepetitions: 1\ndwell_s: 0.5\n"
    "rest_deg: [30, 20, 0, 90, 0, -5, 0]\nwaypoints:\n  - {elbow: 20}\n  - {elbow: 110}\n";

TEST(Exercise, EveryShippedExerciseStaysInsideTheWorkspaceWithContinuousVelocity) {
  const kinematics::RobotModel model = testing::shipped_robot();
  int count = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(EXOSERVO_SOURCE_DIR) + "/config/exercises")) {
    if (exercise_space(entry.path().string()) != TaskSpace::kJoint) continue;  // tests/control/cartesian_exercise_test.cpp
    const Exercise ex = load_exercise(entry.path().string(), model);
    const JointTrajectory traj = exercise_trajectory(ex);
    ++count;
    EXPECT_FALSE(moving_joints(ex).empty()) << ex.name;
    TrajectorySample previous = traj.sample(0.0);
    for (double t = 0.0; t <= traj.duration() + 0.5; t += 0.001) {
      const TrajectorySample s = traj.sample(t);
      for (int j = 0; j < core::kDof; ++j) {
        const auto& l = model.joints[static_cast<std::size_t>(j)].limits;
        ASSERT_GE(s.q[j], l.lower + deg_to_rad(kExerciseMarginDeg) - 1e-9) << ex.name << " joint " << j + 1;
        ASSERT_LE(s.q[j], l.upper - deg_to_rad(kExerciseMarginDeg) + 1e-9) << ex.name << " joint " << j + 1;
      }
      // Continuous velocity: over 1 ms it changes by |q̈| · 1 ms, never by a step.
      EXPECT_LT((s.dq - previous.dq).cwiseAbs().maxCoeff(), 0.05) << ex.name << " at t = " << t;
      EXPECT_LE(s.dq.cwiseAbs().maxCoeff(), ex.max_speed * (1 + 1e-3)) << ex.name;
      previous = s;
    }
    // It starts and ends at rest.
    EXPECT_LT((traj.sample(0).q - ex.rest).norm(), 1e-12) << ex.name;
    EXPECT_LT((traj.sample(traj.duration()).q - ex.rest).norm(), 1e-12) << ex.name;
  }
  EXPECT_GE(count, 9);
}

TEST(Exercise, TheElbowExercisesAreThoseOfSeed000) {
  const kinematics::RobotModel model = testing::shipped_robot();
  const Exercise slow = load_exercise(testing::shipped_file("exercises", "elbow-flexion-slow"), model);
  const Exercise fast = load_exercise(testing::shipped_file("exercises", "elbow-flexion-fast"), model);
  const Exercise both = load_exercise(testing::shipped_file("exercises", "elbow-forearm"), model);
  EXPECT_NEAR(rad_to_deg(slow.rest[3]), 90.0, 1e-12);  // begins with the elbow at 90°
  EXPECT_NEAR(rad_to_deg(exercise_trajectory(slow).peak_speed()), 25.0, 0.01);
  EXPECT_NEAR(rad_to_deg(exercise_trajectory(fast).peak_speed()), 60.0, 0.02);
  EXPECT_NEAR(rad_to_deg(exercise_trajectory(both).peak_speed()), 100.0, 0.05);
  EXPECT_EQ(moving_joints(slow), std::vector<int>{3});
  EXPECT_EQ(moving_joints(both), (std::vector<int>{3, 4}));
  // Pronate (forearm −) while extending (elbow −), then supinate while flexing.
  EXPECT_LT(both.waypoints[0][3], both.rest[3]);
  EXPECT_LT(both.waypoints[0][4], both.rest[4]);
  EXPECT_GT(both.waypoints[1][3], both.waypoints[0][3]);
  EXPECT_GT(both.waypoints[1][4], both.waypoints[0][4]);
}

TEST(Exercise, AJointOutsideTheWorkspaceIsRejectedNamingTheJointAndValue) {
  const kinematics::RobotModel model = testing::shipped_robot();
  std::string text = kValid;
  text.replace(text.find("{elbow: 110}"), 12, "{elbow: 118}");
  const std::string path = testing::write_temp_file("elbow_too_far", text);
  EXPECT_EQ(message_of(path, model), path +
                                         ":10: waypoints[1].elbow: joint 4 (elbow) = 118° is outside the workspace "
                                         "[5°, 115°] (Table 2 less a 5° margin) (value: 118)");
  std::string rest = kValid;
  rest.replace(rest.find("[30, 20, 0, 90"), 14, "[30, 20, 0, 130");
  const std::string rest_path = testing::write_temp_file("rest_too_far", rest);
  EXPECT_NE(message_of(rest_path, model).find("joint 4 (elbow) = 130°"), std::string::npos);
}

TEST(Exercise, APathThatOvershootsBetweenWaypointsIsRejected) {
  const kinematics::RobotModel model = testing::shipped_robot();
  std::string text = kValid;
  // No rest at the turning points: the C² spline swings past 115° between them.
  text.replace(text.find("dwell_s: 0.5"), 12, "dwell_s: 0.0");
  text.replace(text.find("{elbow: 20}"), 11, "{elbow: 115}");
  text.replace(text.find("{elbow: 110}"), 12, "{elbow: 6}");
  const std::string message = message_of(testing::write_temp_file("overshoot", text), model);
  EXPECT_NE(message.find("the trajectory between the waypoints takes joint 4 (elbow)"), std::string::npos) << message;
}

TEST(Exercise, BadFilesAreRejectedWithClearMessages) {
  const kinematics::RobotModel model = testing::shipped_robot();
  struct Case {
    std::string from, to, expected;
  };
  for (const Case& c : {Case{"{elbow: 20}", "{ellbow: 20}", "waypoints[0].ellbow: unknown joint 'ellbow'"},
                        Case{"profile: cubic", "profile: linear", "profile: profile must be 'cubic' or 'quintic'"},
                        Case{"max_velocity_deg_s: 30", "max_velocity_deg_s: 500", "max_velocity_deg_s: out of range"},
                        Case{"max_velocity_deg_s: 30", "max_velocity_deg_s: 30\nmax_acceleration_deg_s2: 100",
                             "max_acceleration_deg_s2 needs profile: quintic"},
                        Case{"repetitions: 1\n", "", "repetitions: missing key"},
                        Case{"space: joint", "space: joint\ncolour: red", "colour: unknown key"},
                        Case{"space: joint", "space: cartesian", "only 'joint' exercises"},
                        Case{"[30, 20, 0, 90, 0, -5, 0]", "[30, 20, 0, 90, 0]", "expected a list of 7 items"}}) {
    std::string text = kValid;
    text.replace(text.find(c.from), c.from.size(), c.to);
    const std::string message = message_of(testing::write_temp_file("bad_exercise", text), model);
    EXPECT_NE(message.find(c.expected), std::string::npos) << "expected: " << c.expected << "\ngot: " << message;
  }
}

}  // namespace
}  // namespace exoservo::control
