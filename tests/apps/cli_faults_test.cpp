// `exoservo faults`: the fault matrix in virtual time through the driver protocol.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

#include "cli_run.hpp"

namespace exoservo {
namespace {

using testing::CliRun;
using testing::fresh_dir;
using testing::run;
using testing::slurp;

TEST(Faults, ListsItsCases) {
  const CliRun r = run("faults --list");
  ASSERT_EQ(r.exit_code, 0);
  for (const char* name : {"baseline", "loss-1pct", "loss-burst-30-states", "controller-killed", "encoder-stuck",
                           "camera-dropout-10s", "spastic-catch"}) {
    EXPECT_NE(r.out.find(std::string(name) + "\n"), std::string::npos) << name;
  }
}

TEST(Faults, AnUnknownCaseIsBadInputAndWritesNothing) {
  const std::string dir = fresh_dir("faults_unknown");
  const CliRun r = run("faults --cases baseline,nosuch --out " + dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no case named 'nosuch'"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir));
}

TEST(Faults, TheProtocolIsTransparentAndItsWatchdogsAct) {
  const std::string dir = fresh_dir("faults_some");
  const CliRun r = run("faults --quiet --cases baseline,controller-killed,crc-corruption-1pct,nan-state-1-tick,"
                       "loss-burst-30-states,spastic-catch --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const nlohmann::json rows = nlohmann::json::parse(slurp(dir + "/faults.json"));
  ASSERT_EQ(rows.size(), 6u);
  std::map<std::string, nlohmann::json> by_case;
  for (const auto& row : rows) by_case[row["case"]] = row;

  // Without a fault the driver protocol changes nothing: the same session as `sim` driving the
  // plant directly, to the bit (the same log).
  const CliRun direct = run("sim --quiet --exercise elbow-flexion-slow --controller ctc --camera off --out " + dir + "/direct");
  ASSERT_EQ(direct.exit_code, 0) << direct.err;
  EXPECT_EQ(slurp(dir + "/baseline/log.csv"), slurp(dir + "/direct/log.csv"));
  EXPECT_EQ(by_case["baseline"]["outcome"], "tracked");

  // The controller falls silent at 4 s: the robot brakes at its first tick more than 10 ms later
  // (virtual time: exactly one 0.5 ms tick after the limit at most).
  const nlohmann::json& killed = by_case["controller-killed"];
  EXPECT_GT(killed["watchdog_silent_ms"].get<double>(), 10.0);
  EXPECT_LE(killed["watchdog_silent_ms"].get<double>(), 10.5 + 1e-9);
  EXPECT_NE(killed["outcome"].get<std::string>().find("robot braked by its watchdog"), std::string::npos);
  EXPECT_EQ(killed["robot"]["watchdog_brakes"], 1);

  // A flipped bit is refused by the CRC on both sides and the session goes on.
  const nlohmann::json& crc = by_case["crc-corruption-1pct"];
  EXPECT_GT(crc["link"]["corrupt"].get<int>(), 0);
  EXPECT_GT(crc["robot"]["corrupt"].get<int>(), 0);
  EXPECT_EQ(crc["outcome"], "tracked");
  // One state with a NaN is refused at decode: one corrupt packet, one stale tick more.
  EXPECT_EQ(by_case["nan-state-1-tick"]["link"]["corrupt"], 1);
  EXPECT_EQ(by_case["nan-state-1-tick"]["nan_commands"], 0);
  // 15 ms without a state is beyond the 10 ms link timeout: the supervisor stops the exercise.
  EXPECT_EQ(by_case["loss-burst-30-states"]["outcome"], "stopped (communication)");
  // The spastic catch pauses the exercise, which resumes and runs to its end (a pause is not a stop).
  const std::string spastic = by_case["spastic-catch"]["outcome"].get<std::string>();
  EXPECT_EQ(spastic.rfind("tracked; paused ", 0), 0u) << spastic;
  for (const auto& row : rows) {
    EXPECT_TRUE(row["safe"].get<bool>()) << row.dump();
  }
  EXPECT_NE(slurp(dir + "/faults.md").find("| controller-killed |"), std::string::npos);
}


TEST(Faults, AStuckEncoderAndAWeakDriveBrakeInsteadOfHolding) {
  // The two cases a hold cannot make safe: it would act on the frozen reading, or through the
  // drive that cannot carry the arm. Both brake, and the true arm stays in its workspace.
  const std::string dir = fresh_dir("faults_brake");
  const CliRun r = run("faults --quiet --cases encoder-stuck,torque-saturation --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const nlohmann::json rows = nlohmann::json::parse(slurp(dir + "/faults.json"));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0]["outcome"], "stopped (sensor_fault)");
  EXPECT_EQ(rows[1]["outcome"], "stopped (actuator_fault)");
  for (const auto& row : rows) {
    EXPECT_TRUE(row["safe"].get<bool>()) << row.dump();
    EXPECT_EQ(row["envelope_violation_max_deg"].get<double>(), 0.0) << row.dump();
  }
  // The event names the joint (1-based in metrics.json): the elbow.
  const nlohmann::json m = nlohmann::json::parse(slurp(dir + "/encoder-stuck/metrics.json"));
  EXPECT_EQ(m["safety"]["events"][0]["kind"], "sensor_fault");
  EXPECT_EQ(m["safety"]["events"][0]["joint"], 4);
}

}  // namespace
}  // namespace exoservo

namespace exoservo {
namespace {

// A copy of the shipped configuration whose faults/ the test spoils, used through
// EXOSERVO_CONFIG_DIR; `faults --list` must refuse it with exit 2 and name the problem.
testing::CliRun list_with_faults(const std::string& stem, const std::function<void(const std::string&)>& spoil) {
  const std::string dir = fresh_dir(stem);
  std::filesystem::copy(EXOSERVO_SOURCE_CONFIG_DIR, dir, std::filesystem::copy_options::recursive);
  spoil(dir + "/faults");
  setenv("EXOSERVO_CONFIG_DIR", dir.c_str(), 1);
  const testing::CliRun r = run("faults --list");
  unsetenv("EXOSERVO_CONFIG_DIR");
  return r;
}

TEST(Faults, CaseFilesThatCannotBeTrustedAreRefused) {
  const auto write = [](const std::string& path, const std::string& text) { std::ofstream(path) << text; };
  const std::string base = "what: \"x\"\nexercise: elbow-flexion-slow\n";
  // A file that does not carry its own case's name.
  testing::CliRun r = list_with_faults("faults_misnamed", [&](const std::string& d) {
    write(d + "/extra.yaml", "name: baseline\nseed: 5000\n" + base);
  });
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("must be named extra"), std::string::npos) << r.err;
  // A second case with a seed another already has (whatever its place in the folder).
  r = list_with_faults("faults_same_seed", [&](const std::string& d) {
    write(d + "/zz-late.yaml", "name: zz-late\nseed: 1000\n" + base);
  });
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("seed 1000"), std::string::npos) << r.err;
  // An unknown key in a case.
  r = list_with_faults("faults_unknown_key", [&](const std::string& d) {
    write(d + "/odd.yaml", "name: odd\nseed: 5001\nsensors: {}\n" + base);
  });
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("sensors"), std::string::npos) << r.err;
  // No cases at all: a clear error, not an internal one.
  r = list_with_faults("faults_none", [](const std::string& d) { std::filesystem::remove_all(d); });
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("faults: no such folder"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace exoservo
