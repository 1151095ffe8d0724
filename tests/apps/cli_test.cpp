// The exoservo binary, run as a user runs it: output, JSON and exit codes.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "exoservo/kinematics/dynamics.hpp"
#include "exoservo/kinematics/jacobian.hpp"
#include "models.hpp"

namespace exoservo {
namespace {

struct CliRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

CliRun run(const std::string& args) {
  // CTest runs test cases in parallel processes: each gets its own capture files.
  const std::string stem = ::testing::TempDir() + "/cli_" + std::to_string(getpid());
  const std::string out = stem + ".out";
  const std::string err = stem + ".err";
  const std::string command = std::string(EXOSERVO_BINARY) + " " + args + " >" + out + " 2>" + err;
  const int status = std::system(command.c_str());
  CliRun r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

TEST(Cli, VersionAndHelpSucceed) {
  const CliRun version = run("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_EQ(version.out.rfind("exoservo 0.", 0), 0u) << version.out;
  const CliRun help = run("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("model"), std::string::npos);
  EXPECT_NE(help.out.find("fk"), std::string::npos);
}

TEST(Cli, UnknownSubcommandIsBadInput) { EXPECT_EQ(run("bogus").exit_code, 2); }

TEST(Cli, ModelPrintsTheTables) {
  const CliRun r = run("model");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* expected : {"shoulder_horizontal", "wrist_flexion", "3.475", "0.2670", "140.0", "-90.0"}) {
    EXPECT_NE(r.out.find(expected), std::string::npos) << expected << "\n" << r.out;
  }
}

TEST(Cli, FkJsonMatchesTheLibraryToFullPrecision) {
  const CliRun r = run("fk --q-deg 10,20,-30,45,12.5,-10,25 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("T_base_tool") && j.contains("jacobian") && j.contains("gravity_torque"));

  const kinematics::RobotModel model = testing::shipped_robot();
  kinematics::Vector7 q;
  q << 10, 20, -30, 45, 12.5, -10, 25;
  q *= core::kPi / 180.0;
  kinematics::Frames f;
  kinematics::forward_kinematics(model, q, f);
  const Eigen::Matrix4d T = f.T_base_tool.matrix();
  const core::Matrix67 J = kinematics::tool_jacobian(f);
  const core::Vector7 G = kinematics::gravity_torque(model, f);
  ASSERT_EQ(j["T_base_tool"].size(), 4u);
  ASSERT_EQ(j["jacobian"].size(), 6u);
  ASSERT_EQ(j["gravity_torque"].size(), 7u);
  for (int r4 = 0; r4 < 4; ++r4) {
    for (int c = 0; c < 4; ++c) {
      EXPECT_EQ(j["T_base_tool"][r4][c].get<double>(), T(r4, c));
    }
  }
  for (int r6 = 0; r6 < 6; ++r6) {
    ASSERT_EQ(j["jacobian"][r6].size(), 7u);
    for (int c = 0; c < 7; ++c) {
      EXPECT_EQ(j["jacobian"][r6][c].get<double>(), J(r6, c));
    }
  }
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(j["gravity_torque"][i].get<double>(), G[i]);
  }
}

TEST(Cli, FkTextShowsPoseJacobianAndGravity) {
  const CliRun r = run("fk --q-deg 0,90,0,90,0,0,0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("position (m):   0.250000"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Jacobian"), std::string::npos);
  EXPECT_NE(r.out.find("Gravity torque"), std::string::npos);
}

TEST(Cli, FkRejectsBadInputWithExitCodeTwo) {
  struct Case {
    const char* args;
    const char* message;
  };
  for (const Case& c :
       {Case{"fk --q-deg 0,90,0,90,0,0", "expected 7 joint angles"},
        Case{"fk --q-deg 0,90,0,abc,0,0,0", "item 4 'abc' is not a finite number"},
        Case{"fk --q-deg 0,90,0,130,0,0,0", "joint 4 (elbow) = 130° is outside the workspace [0°, 120°]"},
        Case{"fk --q-deg 0,90,,90,0,0,0", "item 3 is empty"},
        Case{"fk --q-deg 0,90,0,nan,0,0,0", "not a finite number"}, Case{"fk", "--q-deg is required"},
        Case{"fk --q-deg 0,0,0,0,0,0,0 --robot /nonexistent.yaml", "no file named '/nonexistent.yaml'"}}) {
    const CliRun r = run(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\nstderr: " << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args;
  }
}

TEST(Cli, ABrokenRobotFileIsNamedInTheError) {
  const std::string path = ::testing::TempDir() + "/broken_robot_" + std::to_string(getpid()) + ".yaml";
  std::ofstream(path) << "name: x\njoints: 3\n";
  const CliRun r = run("model --robot " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(path), std::string::npos) << r.err;
}

}  // namespace
}  // namespace exoservo
