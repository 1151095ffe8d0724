#include "exoservo/kinematics/robot_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "exoservo/core/error.hpp"
#include "models.hpp"

namespace exoservo::kinematics {
namespace {

std::string shipped_text() {
  std::ifstream in(testing::shipped_robot_file());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Mutation {
  std::string path;
  int line = 0;  // line of the replaced text in the mutated file
};

// Writes the shipped robot file with the first `from` replaced by `to`.
Mutation mutate(const std::string& from, const std::string& to, const std::string& name) {
  std::string text = shipped_text();
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "fixture text not found: " << from;
  text.replace(at, from.size(), to);
  Mutation m;
  m.path = ::testing::TempDir() + "/" + name + "_" + std::to_string(getpid()) + ".yaml";
  m.line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
  std::ofstream(m.path) << text;
  return m;
}

ConfigError load_error(const std::string& path) {
  try {
    load_robot_model(path);
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "loading " << path << " did not throw ConfigError";
  return ConfigError(path, 0, "", "", "none");
}

void expect_error(const ConfigError& e, const Mutation& m, int line_offset, const std::string& key,
                  const std::string& value, const std::string& problem) {
  EXPECT_EQ(e.file(), m.path);
  EXPECT_EQ(e.line(), m.line + line_offset) << e.what();
  EXPECT_EQ(e.key(), key) << e.what();
  EXPECT_EQ(e.value(), value) << e.what();
  EXPECT_NE(std::string(e.what()).find(problem), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find(m.path), std::string::npos) << e.what();
}

TEST(RobotFile, ShippedFileHoldsTheTablesOfSeed001) {
  const RobotModel model = testing::shipped_robot();
  EXPECT_EQ(model.name, "ets-marse");
  const double d[] = {0.145, 0, 0.25, 0, 0.267, 0, 0};
  const double alpha_deg[] = {0, -90, 90, -90, 90, -90, -90};
  const double mass[] = {3.475, 3.737, 0, 2.066, 0, 0.779, 0.496};
  const double lower_deg[] = {0, 0, -85, 0, -85, -30, -50};
  const double upper_deg[] = {140, 140, 75, 120, 85, 20, 60};
  for (std::size_t i = 0; i < 7; ++i) {
    const Joint& j = model.joints[i];
    EXPECT_DOUBLE_EQ(j.dh.d, d[i]);
    EXPECT_DOUBLE_EQ(j.dh.a, 0.0);
    EXPECT_NEAR(core::rad_to_deg(j.dh.alpha), alpha_deg[i], 1e-12);
    EXPECT_DOUBLE_EQ(j.link.mass, mass[i]);
    EXPECT_NEAR(core::rad_to_deg(j.limits.lower), lower_deg[i], 1e-12);
    EXPECT_NEAR(core::rad_to_deg(j.limits.upper), upper_deg[i], 1e-12);
  }
  EXPECT_NEAR(model.joints[5].dh.theta_offset, -core::kPi / 2, 1e-15);  // θ6 − π/2
  // Table 3 centres of mass are distances along the limb from the proximal joint.
  EXPECT_NEAR(model.joints[0].link.com.z() + 0.145, 0.0984, 1e-12);
  EXPECT_NEAR(-model.joints[1].link.com.y(), 0.1959, 1e-12);
  EXPECT_NEAR(-model.joints[3].link.com.y(), 0.163, 1e-12);
  EXPECT_NEAR(model.joints[5].link.com.x(), 0.121, 1e-12);
  EXPECT_NEAR(model.joints[6].link.com.x(), 0.0622, 1e-12);
  EXPECT_EQ(model.gravity, Vector3(0, 0, 9.81));
}

TEST(RobotFile, UnknownKeyIsRejected) {
  const Mutation m = mutate("  - name: elbow\n", "  - name: elbow\n    colour: red\n", "unknown_key");
  expect_error(load_error(m.path), m, 1, "joints[3].colour", "", "unknown key");
}

TEST(RobotFile, UnknownTopLevelKeyIsRejected) {
  const Mutation m = mutate("name: ets-marse\n", "name: ets-marse\ncolour: red\n", "unknown_top_key");
  expect_error(load_error(m.path), m, 1, "colour", "", "unknown key");
}

TEST(RobotFile, MissingFieldIsRejected) {
  const Mutation m = mutate("    max_torque_nm: 15\n", "", "missing_field");
  const ConfigError e = load_error(m.path);
  EXPECT_EQ(e.key(), "joints[2].max_torque_nm");
  EXPECT_NE(std::string(e.what()).find("missing key"), std::string::npos);
  EXPECT_GT(e.line(), 0);
}

TEST(RobotFile, WrongTypeIsRejected) {
  const Mutation m = mutate("max_torque_nm: 15", "max_torque_nm: fifteen", "wrong_type");
  expect_error(load_error(m.path), m, 0, "joints[2].max_torque_nm", "fifteen", "expected a number");
}

TEST(RobotFile, ValueOutOfRangeIsRejected) {
  const Mutation m = mutate("mass_kg: 2.066", "mass_kg: -2.066", "negative_mass");
  expect_error(load_error(m.path), m, 0, "joints[3].link.mass_kg", "-2.066", "out of range");
}

TEST(RobotFile, ReversedWorkspaceIsRejected) {
  const Mutation m = mutate("workspace_deg: [0, 120]", "workspace_deg: [120, 0]", "reversed_workspace");
  expect_error(load_error(m.path), m, 0, "joints[3].workspace_deg", "a list of 2 items", "lower < upper");
}

TEST(RobotFile, NonPhysicalInertiaIsRejected) {
  const Mutation m = mutate("[0.013234, 0.002914, 0.013565", "[0.5, 0.002914, 0.013565", "bad_inertia");
  expect_error(load_error(m.path), m, 0, "joints[3].link.inertia_kgm2", "a list of 6 items", "triangle inequality");
}

TEST(RobotFile, UnknownLengthNameIsRejected) {
  const Mutation m = mutate("d_m: d_e", "d_m: d_x", "unknown_length");
  expect_error(load_error(m.path), m, 0, "joints[2].dh.d_m", "d_x", "unknown length name");
}

TEST(RobotFile, WrongNumberOfJointsIsRejected) {
  std::string text = shipped_text();
  text.erase(text.find("  - name: wrist_flexion"));
  const std::string path = ::testing::TempDir() + "/six_joints_" + std::to_string(getpid()) + ".yaml";
  std::ofstream(path) << text;
  const ConfigError e = load_error(path);
  EXPECT_EQ(e.key(), "joints");
  EXPECT_NE(std::string(e.what()).find("expected a list of 7 items, found 6"), std::string::npos) << e.what();
}

TEST(RobotFile, SyntaxErrorIsRejectedWithItsLine) {
  const Mutation m = mutate("workspace_deg: [0, 120]", "workspace_deg: [0, 120", "syntax");
  const ConfigError e = load_error(m.path);
  EXPECT_NE(std::string(e.what()).find("not valid YAML"), std::string::npos) << e.what();
  EXPECT_GE(e.line(), m.line);
}

TEST(RobotFile, MissingFileIsRejected) {
  const ConfigError e = load_error("/nonexistent/ets-marse.yaml");
  EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
}

}  // namespace
}  // namespace exoservo::kinematics
