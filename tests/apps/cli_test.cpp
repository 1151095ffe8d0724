// The exoservo binary, run as a user runs it: output, JSON and exit codes.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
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

std::string fresh_dir(const std::string& stem) {
  const std::string dir = ::testing::TempDir() + "/" + stem + "_" + std::to_string(getpid());
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(Cli, ListsWhatIsShipped) {
  const CliRun exercises = run("exercises");
  ASSERT_EQ(exercises.exit_code, 0) << exercises.err;
  for (const char* name : {"elbow-flexion-slow", "elbow-flexion-fast", "elbow-forearm", "shoulder-vertical-flexion",
                           "shoulder-horizontal-flexion", "shoulder-rotation", "forearm-pronation-supination",
                           "wrist-flexion-extension", "wrist-deviation"}) {
    EXPECT_NE(exercises.out.find(name), std::string::npos) << name;
  }
  const CliRun controllers = run("controllers");
  ASSERT_EQ(controllers.exit_code, 0);
  for (const char* name : {"pid", "ctc", "smc"}) {
    EXPECT_NE(controllers.out.find(name), std::string::npos) << name;
  }
  const CliRun subjects = run("subjects");
  ASSERT_EQ(subjects.exit_code, 0);
  for (const char* name : {"s1 ", "s2 ", "s3 ", "s1-spastic"}) {
    EXPECT_NE(subjects.out.find(name), std::string::npos) << name;
  }
}

TEST(Cli, SimWritesMetricsLogAndReport) {
  const std::string dir = fresh_dir("sim_run");
  const CliRun r = run("sim --exercise wrist-deviation --controller ctc --subject s2 --seed 3 --quiet --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("wrist-deviation · ctc · s2 (seed 3)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("6 wrist_deviation"), std::string::npos) << r.out;
  const nlohmann::json m = nlohmann::json::parse(slurp(dir + "/metrics.json"));
  EXPECT_EQ(m["schema"], "exoservo.metrics/1");
  EXPECT_EQ(m["controller"], "ctc");
  EXPECT_EQ(m["exercise"], "wrist-deviation");
  EXPECT_EQ(m["subject"], "s2");
  EXPECT_EQ(m["seed"], 3);
  EXPECT_EQ(m["dt_s"], 0.0005);
  EXPECT_GT(m["ticks"].get<long>(), 20000);
  EXPECT_GT(m["joint"]["max_abs_error_deg"][5].get<double>(), 0.0);
  const std::string csv = slurp(dir + "/log.csv");
  EXPECT_EQ(csv.rfind("t_s,q_ref1_rad", 0), 0u);
  // 500 rows per simulated second (the default log rate).
  const double rows = static_cast<double>(std::count(csv.begin(), csv.end(), '\n') - 1);
  EXPECT_NEAR(rows / m["duration_s"].get<double>(), 500.0, 5.0);
  const std::string html = slurp(dir + "/report.html");
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_NE(html.find("wrist_deviation"), std::string::npos);
}

TEST(Cli, SimRefusesAFolderThatIsNotEmptyAndLeavesItAlone) {
  const std::string dir = fresh_dir("sim_full");
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/metrics.json") << "precious\n";
  const CliRun r = run("sim --exercise wrist-deviation --quiet --out " + dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("not empty"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(dir + "/metrics.json"), "precious\n");
}

TEST(Cli, SimRejectsBadNamesAndFilesBeforeWritingAnything) {
  const std::string dir = fresh_dir("sim_bad");
  const std::string bad_exercise = testing::write_temp_file("bad_ex", "name: x\nspace: joint\n");
  for (const std::string& args :
       std::vector<std::string>{"--controller lqr", "--subject nobody", "--exercise " + bad_exercise,
                                "--config /nonexistent/session.yaml"}) {
    const CliRun r = run("sim --quiet --out " + dir + " " + args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_FALSE(r.err.empty()) << args;
    EXPECT_FALSE(std::filesystem::exists(dir)) << args;
  }
  const CliRun r = run("sim --quiet --out " + dir + " --exercise " + bad_exercise);
  EXPECT_NE(r.err.find(bad_exercise), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("missing key"), std::string::npos) << r.err;
}

TEST(Cli, CompareRunsTheGridAndWritesTablesAndACombinedReport) {
  const std::string dir = fresh_dir("compare");
  const CliRun r =
      run("compare --exercises wrist-deviation --controllers pid,smc --subjects s1,s3 --quiet --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = slurp(dir + "/comparison.md");
  EXPECT_EQ(std::count(md.begin(), md.end(), '\n'), 2 + 4);  // header, rule, four runs
  const nlohmann::json j = nlohmann::json::parse(slurp(dir + "/comparison.json"));
  ASSERT_EQ(j["runs"].size(), 4u);
  EXPECT_EQ(j["runs"][0]["controller"], "pid");
  EXPECT_EQ(j["runs"][3]["subject"], "s3");
  EXPECT_TRUE(std::filesystem::exists(dir + "/wrist-deviation--smc--s3/report.html"));
  EXPECT_NE(slurp(dir + "/report.html").find("<svg"), std::string::npos);
}

}  // namespace
}  // namespace exoservo
