// `exoservo robot-server` and `exoservo run` on loopback, on the wall clock, as two processes: a
// session completes and its recording checks and replays; a killed controller is braked within
// the server's watchdog; SIGINT stops in a controlled way; bad robots are refused before any
// torque. Wall-clock tests: their binary runs serially (tests/CMakeLists.txt), and nothing here
// gates on a timing figure except the watchdog's bound, which the server's own lateness widens,
// and a stop that a stall of the machine explains (stall_excuses_the_stop, live_helpers.hpp):
// then what the stop prevents from being judged is skipped, visibly, and the rest still is.
// Where a test is about what a session does rather than about the watchdogs, both watchdogs are
// set to 200 ms (kRelaxed): a virtual machine can stall a process for more than 10 ms.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <csignal>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "cli_run.hpp"
#include "exoservo/datasets/reader.hpp"
#include "live_helpers.hpp"
#include "exoservo/robotlink/protocol.hpp"
#include "exoservo/robotlink/udp_socket.hpp"

namespace exoservo {
namespace {

using testing::CliRun;
using testing::fresh_dir;
using testing::run;
using testing::slurp;
using namespace testing;  // live_helpers.hpp

// The server's truth log put on the run's recording (dataset add-truth): each tick's true joints
// are what its encoders read, less the encoder's zero offset (a constant per joint, within the
// session file's plant.encoder.zero_offset_deg: the homing error the plant draws), to one count of
// the encoder (its resolution, from the session file the recording keeps) plus the motion over two
// robot ticks (the state's age at the tick, and the log's row nearest to it, each up to one). A
// virtual machine may stall either process, so 99 % of the ticks, not all, must be within it. Then
// the recording checks, exports its true trajectory and replays with the truth scored.
void expect_truth_matches_the_encoders(const std::string& rec, const std::string& truth_log) {
  const CliRun add = run("dataset add-truth " + rec + " " + truth_log);
  ASSERT_EQ(add.exit_code, 0) << add.out << add.err;
  const YAML::Node session = YAML::Load(YAML::LoadFile(rec + "/meta.yaml")["files"]["session"].as<std::string>());
  const std::vector<double> counts = session["plant"]["encoder"]["counts_per_rev"].as<std::vector<double>>();
  const double zero_offset_bound = session["plant"]["encoder"]["zero_offset_deg"].as<double>() * M_PI / 180.0;
  ASSERT_EQ(counts.size(), 7u);
  datasets::StreamReader<datasets::JointRow> joints(rec, datasets::kJoints);
  datasets::StreamReader<datasets::TruthRow> truth(rec, datasets::kTruth);
  datasets::JointRow encoders;
  datasets::TruthRow row;
  std::vector<std::array<double, 7>> difference, slack;
  while (joints.next(encoders)) {
    ASSERT_TRUE(truth.next(row)) << "a truth row for every tick";
    ASSERT_EQ(row.t_ns, encoders.t_ns);
    std::array<double, 7> d{}, e{};
    for (int j = 0; j < 7; ++j) {
      const auto i = static_cast<std::size_t>(j);
      d[i] = encoders.q[j] - row.q[j];
      e[i] = 2.0 * M_PI / counts[i] + std::abs(encoders.dq[j]) * 0.001 + 1e-12;
    }
    difference.push_back(d);
    slack.push_back(e);
  }
  const std::size_t rows = difference.size();
  ASSERT_GT(rows, 1000u);
  std::array<double, 7> offset{};
  for (std::size_t j = 0; j < 7; ++j) {  // each joint's offset: its median difference
    std::vector<double> column;
    for (const auto& d : difference) column.push_back(d[j]);
    std::nth_element(column.begin(), column.begin() + static_cast<std::ptrdiff_t>(rows / 2), column.end());
    offset[j] = column[rows / 2];
    EXPECT_LE(std::abs(offset[j]), zero_offset_bound + 2.0 * M_PI / counts[j]) << "joint " << j + 1;
  }
  std::size_t within = 0;
  for (std::size_t k = 0; k < rows; ++k) {
    bool ok = true;
    for (std::size_t j = 0; j < 7; ++j) ok = ok && std::abs(difference[k][j] - offset[j]) <= slack[k][j];
    within += ok ? 1 : 0;
  }
  EXPECT_GE(within, 0.99 * static_cast<double>(rows))
      << within << " of " << rows << " ticks within a count and two ticks of motion of the zero offset";

  EXPECT_EQ(run("dataset check " + rec).exit_code, 0);
  const CliRun tum = run("dataset export " + rec + " --tum " + rec + "-true.tum --truth");
  EXPECT_EQ(tum.exit_code, 0) << tum.err;
  const CliRun replay = run("replay " + rec + " --quiet --out " + rec + "-replay-truth");
  ASSERT_EQ(replay.exit_code, 0) << replay.out << replay.err;
  EXPECT_TRUE(read_json(rec + "-replay-truth/metrics.json")["replay"].contains("against_truth"));
  // Once only: the recording's truth is never overwritten.
  EXPECT_EQ(run("dataset add-truth " + rec + " " + truth_log).exit_code, 2);
}

TEST(LiveSession, CompletesAndItsRecordingChecksAndReplays) {
  const std::string dir = fresh_dir("live_complete");
  const std::string exercise = short_exercise(dir, 1);
  const std::string port = std::to_string(free_port());
  Background server("robot-server --quiet --duration 60 --port " + port + kRelaxedServer + " --truth " + dir + "/truth",
                    dir + "/server");
  await_listening(server);
  // --rt: its mlockall and priority (or the OS's refusal) come between the robot's first state
  // and the first tick, and must not let the robot's watchdog fire.
  const CliRun r = run("run --quiet" + kRt + kRelaxedRun + " --robot udp://127.0.0.1:" + port + " --exercise " + exercise +
                       " --controller ctc --out " + dir + "/out --record " + dir + "/rec");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const nlohmann::json m = read_json(dir + "/out/metrics.json");
  EXPECT_EQ(m["live"]["realtime_requested"].get<bool>(), !kRt.empty());
  EXPECT_EQ(m["scored_against"], "the encoders through the nominal model (a live run has no truth)");
  // A stop excused by a stall of the machine (stall_excuses_the_stop) leaves tracking unjudged
  // and the test skipped at its end; everything else below still holds.
  const bool excused = m["live"]["stop_cause"] != "the exercise finished" && stall_excuses_the_stop(m);
  if (!excused) {
    EXPECT_EQ(m["live"]["stop_cause"], "the exercise finished") << timing_and_safety(m);
    EXPECT_FALSE(m["safety"]["stopped"].get<bool>()) << timing_and_safety(m);
  }
  // Both sides run at 2 kHz: each tick should find about one new state. At least half of them
  // fresh is a check that the link works, not a timing figure (those are docs/results.md's); none
  // is corrupt on loopback.
  EXPECT_EQ(m["link"]["corrupt"], 0);
  EXPECT_GT(m["link"]["states"].get<double>(), 0.5 * m["ticks"].get<double>());
  EXPECT_GT(m["link"]["round_trip_ms_p50"].get<double>(), 0.0);
  // The elbow followed its 10° move: the error is a small part of the move (a check that the
  // session tracks at all; the same law and exercise in `sim`, `exoservo sim --exercise
  // short-elbow.yaml --controller ctc --camera off`, reach 0.78° at most, and the live figure of
  // a 60 s run is in docs/results.md). A stall of 10–50 ms moves the 25°/s reference 0.25–1.25°.
  if (!excused) {
    EXPECT_LT(m["joint"]["max_abs_error_deg"][3].get<double>(), 2.0) << timing_and_safety(m);
  }
  EXPECT_TRUE(std::filesystem::exists(dir + "/out/report.html"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/out/log.csv"));

  const CliRun check = run("dataset check " + dir + "/rec");
  EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
  const CliRun replay = run("replay " + dir + "/rec --quiet --out " + dir + "/replay");
  ASSERT_EQ(replay.exit_code, 0) << replay.out << replay.err;
  // Open loop on the recorded encoders and times, the same law gives the same torque.
  EXPECT_LT(read_json(dir + "/replay/metrics.json")["replay"]["torque_rms_difference_nm"].get<double>(), 1e-6);

  server.signal(SIGINT);
  EXPECT_EQ(server.wait(), 0);
  const std::string log = server.out();
  EXPECT_NE(log.find(": torque\n"), std::string::npos) << log;
  EXPECT_NE(log.find(": brake\n"), std::string::npos) << "the run ends by braking the robot\n" << log;
  EXPECT_NE(log.find("0 watchdog brakes"), std::string::npos) << log;
  EXPECT_NE(log.find("truth: "), std::string::npos) << log;
  expect_truth_matches_the_encoders(dir + "/rec", dir + "/truth");
  if (excused) {
    GTEST_SKIP() << "tracking not judged: the machine stalled the loop (" << timing_and_safety(m) << ")";
  }
}

// With the joint observer on, a live session's stale ticks (no new state arrived) are recorded as
// such, one joints/ row with fresh 0 for each tick the link counted stale, and the replay, fed them
// as the live loop was, gives the same torque: the observer predicted through the same ticks.
TEST(LiveSession, WithTheObserverTheStaleTicksAreRecordedAndReplayedAsLive) {
  const std::string dir = fresh_dir("live_observer");
  const std::string exercise = short_exercise(dir, 1);
  const std::string session = slurp(EXOSERVO_SOURCE_DIR "/config/sim/default.yaml");
  ASSERT_NE(session.find("observer_bandwidth_hz: 8\n"), std::string::npos);  // the shipped session runs it
  const std::string port = std::to_string(free_port());
  Background server("robot-server --quiet --duration 60 --port " + port + kRelaxedServer, dir + "/server");
  await_listening(server);
  const CliRun r = run("run --quiet" + kRelaxedRun + " --robot udp://127.0.0.1:" + port + " --exercise " + exercise +
                       " --controller ctc --out " + dir + "/out --record " + dir +
                       "/rec");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  server.signal(SIGINT);
  EXPECT_EQ(server.wait(), 0);
  const nlohmann::json m = read_json(dir + "/out/metrics.json");
  datasets::StreamReader<datasets::JointRow> joints(dir + "/rec", datasets::kJoints);
  datasets::JointRow row;
  double stale = 0.0;
  double rows = 0.0;
  while (joints.next(row)) {
    stale += row.fresh ? 0.0 : 1.0;
    rows += 1.0;
  }
  EXPECT_EQ(rows, m["ticks"].get<double>());
  EXPECT_EQ(stale, m["link"]["stale_ticks"].get<double>()) << "a row marked stale for each tick the link counted";
  // Two processes at 2 kHz on two cores: some ticks find no new state (docs/results.md counts
  // thousands a minute); without any this test shows nothing, and says so.
  if (stale == 0.0) {
    GTEST_SKIP() << "no stale tick in this session: nothing to replay as stale";
  }
  const CliRun replay = run("replay " + dir + "/rec --quiet --out " + dir + "/replay");
  ASSERT_EQ(replay.exit_code, 0) << replay.out << replay.err;
  EXPECT_LT(read_json(dir + "/replay/metrics.json")["replay"]["torque_rms_difference_nm"].get<double>(), 1e-6);
}

// A stall of the machine longer than the watchdog, before the kill, brakes the robot first (and
// disarms it: the kill then finds nothing to brake). Such a try says nothing of the kill: it is
// tried once more, and skipped, visibly, if that stalls too.
TEST(LiveSession, AKilledControllerIsBrakedWithinTheWatchdog) {
  std::string stalled;
  for (int attempt = 0; attempt < 2; ++attempt) {
    const std::string dir = fresh_dir("live_kill_" + std::to_string(attempt));
    const std::string exercise = short_exercise(dir, 10);
    const std::string port = std::to_string(free_port());
    Background server("robot-server --quiet --duration 60 --port " + port, dir + "/server");
    await_listening(server);
    Background controller("run --quiet" + kRelaxedRun + " --robot udp://127.0.0.1:" + port + " --exercise " + exercise +
                              " --out " + dir + "/out",
                          dir + "/run");
    await_torque(server);
    const std::string before = server.out();
    const std::size_t before_kill = before.size();
    controller.signal(SIGKILL);
    EXPECT_EQ(controller.wait(), -SIGKILL);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    server.signal(SIGINT);
    EXPECT_EQ(server.wait(), 0);
    const std::string log = server.out();
    if (before.find(": brake\n", before.find(": torque\n")) != std::string::npos) {
      stalled = log;
      continue;
    }
    EXPECT_NE(log.find("watchdog: no valid command", before_kill), std::string::npos)
        << "the kill itself made the watchdog brake\n" << log;
    // The server checks once per 0.5 ms tick: it brakes at the first tick more than 10 ms after
    // the last command, which is at most one period later, plus however late that tick woke (the
    // printed figures are rounded to 0.01 ms).
    // (Parsed by hand: std::regex trips GCC 12's -Wmaybe-uninitialized under the sanitizers.)
    const std::string head = "watchdog: no valid command for ";
    const std::string late_key = "(this tick ";
    int brakes = 0;
    for (std::size_t at = log.find(head); at != std::string::npos; at = log.find(head, at + 1), ++brakes) {
      const std::size_t eol = log.find('\n', at);
      const std::string line = log.substr(at, eol - at);
      ASSERT_NE(line.find("ms (limit 10 ms) → brakes engaged"), std::string::npos) << line;
      const double silent_ms = std::stod(line.substr(head.size()));
      const double late_ms = std::stod(line.substr(line.find(late_key) + late_key.size()));
      EXPECT_GT(silent_ms, 10.0 - 0.01) << log;
      EXPECT_LE(silent_ms, 10.0 + 0.5 + late_ms + 0.01) << log;
    }
    EXPECT_EQ(brakes, 1) << "the kill's, and no other\n" << log;
    const std::size_t last = log.rfind("\nt = ") + 1;
    const std::string last_line = log.substr(last, log.find('\n', last) - last);
    EXPECT_EQ(last_line.substr(last_line.size() - 7), ": brake") << "the robot ends braked\n" << log;
    return;
  }
  GTEST_SKIP() << "twice a stall of the machine braked the robot before the kill; the last server log:\n" << stalled;
}

TEST(LiveSession, SigintStopsThroughTheHoldAndBrakes) {
  const std::string dir = fresh_dir("live_sigint");
  const std::string exercise = short_exercise(dir, 10);
  const std::string port = std::to_string(free_port());
  Background server("robot-server --quiet --duration 60 --port " + port + kRelaxedServer, dir + "/server");
  await_listening(server);
  Background controller("run --quiet" + kRelaxedRun + " --robot udp://127.0.0.1:" + port + " --exercise " + exercise + " --out " + dir +
                            "/out",
                        dir + "/run");
  await_torque(server);
  controller.signal(SIGINT);
  ASSERT_EQ(controller.wait(), 0) << controller.out() << controller.err();
  const nlohmann::json m = read_json(dir + "/out/metrics.json");
  ASSERT_FALSE(m["safety"]["events"].empty());
  // A stall of the machine may have made the supervisor stop the session before the SIGINT: the
  // stop is then the supervisor's, its sequence is checked below all the same, and the test is
  // skipped at its end (the SIGINT's own path was not taken).
  const bool excused = m["safety"]["events"][0]["kind"] != "operator_stop" && stall_excuses_the_stop(m);
  if (excused) {
    EXPECT_EQ(m["live"]["stop_cause"], "the safety supervisor") << timing_and_safety(m);
  } else {
    EXPECT_EQ(m["live"]["stop_cause"], "operator stop (SIGINT/SIGTERM)") << timing_and_safety(m);
    EXPECT_EQ(m["safety"]["events"][0]["kind"], "operator_stop") << timing_and_safety(m);
  }
  // The stop sequence ran: the hold (1 s in the shipped session file) before the session ended.
  EXPECT_GE(m["duration_s"].get<double>() - m["safety"]["events"][0]["t_s"].get<double>(), 1.0 - 0.01);
  server.signal(SIGINT);
  EXPECT_EQ(server.wait(), 0);
  EXPECT_NE(server.out().find(": brake\n"), std::string::npos) << server.out();
  EXPECT_NE(server.out().find("0 watchdog brakes"), std::string::npos) << server.out();
  if (excused) {
    GTEST_SKIP() << "the SIGINT came after the supervisor's stop: the machine stalled the loop (" << timing_and_safety(m)
                 << ")";
  }
}

TEST(LiveSession, NoRobotIsAClearErrorAndNothingIsWritten) {
  const std::string dir = fresh_dir("live_nobody");
  const CliRun r = run("run --quiet --connect-timeout 0.3 --robot udp://127.0.0.1:" + std::to_string(free_port()) +
                       " --exercise elbow-flexion-slow --out " + dir + "/out");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no state from the robot at udp://127.0.0.1:"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out"));
}

TEST(LiveSession, ARobotOfAnotherProtocolVersionIsRefused) {
  const std::string dir = fresh_dir("live_version");
  robotlink::UdpSocket robot({robotlink::kLoopback, 0});
  std::atomic<bool> stop{false};
  std::thread answer([&] {
    // Answers every command with a state of protocol version 2.
    std::array<std::uint8_t, robotlink::kMaxDatagram> buffer{};
    while (!stop) {
      if (!robot.wait(0.05)) continue;
      robotlink::Endpoint from;
      while (robot.receive(buffer.data(), buffer.size(), from) > 0) {
        robotlink::StateBytes bytes;
        robotlink::encode(robotlink::StatePacket{}, bytes);
        bytes[4] = 2;
        robot.send(from, bytes.data(), bytes.size());
      }
    }
  });
  const CliRun r = run("run --quiet --robot udp://127.0.0.1:" + std::to_string(robot.local().port) +
                       " --exercise elbow-flexion-slow --out " + dir + "/out");
  stop = true;
  answer.join();
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("speaks protocol version 2, this controller version 1"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out"));
}

TEST(LiveSession, AnArmAwayFromTheExercisesRestIsRefusedBeforeAnyTorque) {
  const std::string dir = fresh_dir("live_posture");
  std::filesystem::create_directories(dir);
  const std::string port = std::to_string(free_port());
  Background server("robot-server --quiet --duration 60 --start-deg 30,20,0,60,0,-5,0 --port " + port, dir + "/server");
  await_listening(server);
  const CliRun r =
      run("run --quiet --robot udp://127.0.0.1:" + port + " --exercise elbow-flexion-slow --out " + dir + "/out");
  EXPECT_EQ(r.exit_code, 2);
  // The arm rests on its brakes from power-up, which hold it within half a degree under its weight
  // (Plant.BrakedAtOnceAtPowerUpItHoldsFromTheFirstStep).
  const std::string at = "joint 4 (elbow) is at ";
  const std::size_t where = r.err.find(at);
  ASSERT_NE(where, std::string::npos) << r.err;
  EXPECT_NEAR(std::stod(r.err.substr(where + at.size())), 60.0, 0.5) << r.err;
  EXPECT_NE(r.err.find("°, the exercise elbow-flexion-slow starts at 90.0°"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out"));
  server.signal(SIGINT);
  EXPECT_EQ(server.wait(), 0);
  EXPECT_EQ(server.out().find(": torque\n"), std::string::npos) << "no torque was ever applied\n" << server.out();
}

TEST(LiveSession, ACartesianExerciseWithoutACameraIsRefusedBeforeTheRobotIsContacted) {
  const CliRun r = run("run --robot udp://127.0.0.1:9 --exercise reaching --controller adaptive-tde --out /tmp/never");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("a Cartesian exercise needs the camera in the loop: --camera SOURCE"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists("/tmp/never"));
}

TEST(LiveSession, ACameraThatDoesNotOpenIsRefusedBeforeTheRobotIsContacted) {
  const std::string dir = fresh_dir("live_nocamera");
  const std::string robot = " --robot udp://127.0.0.1:9 --exercise reaching --controller adaptive-tde --out " + dir + "/out";
  const CliRun missing = run("run --camera " + dir + "/no-such-video.avi" + robot);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("no-such-video.avi: no such file or folder"), std::string::npos) << missing.err;
  // Nothing listens on this port: the stream cannot be opened.
  const CliRun silent = run("run --camera http://127.0.0.1:" + std::to_string(free_port()) + "/camera.mjpg" + robot);
  EXPECT_EQ(silent.exit_code, 2);
  EXPECT_NE(silent.err.find("cannot open it as a camera, video file or stream"), std::string::npos) << silent.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out"));
}

TEST(LiveSession, ACameraLatencyOutOfRangeIsRefusedBeforeTheCameraOrTheRobot) {
  for (const char* latency : {"-1", "1500"}) {
    const CliRun r = run(std::string("run --robot udp://127.0.0.1:9 --camera /nonexistent --camera-latency-ms ") + latency +
                         " --exercise reaching --controller adaptive-tde --out /tmp/never");
    EXPECT_EQ(r.exit_code, 2) << latency;
    EXPECT_NE(r.err.find("--camera-latency-ms"), std::string::npos) << latency << ": " << r.err;
    EXPECT_NE(r.err.find("not in range"), std::string::npos) << latency << ": " << r.err;  // CLI11's check
  }
  EXPECT_FALSE(std::filesystem::exists("/tmp/never"));
}

TEST(LiveSession, BadAddressesAreRefused) {
  const CliRun r = run("run --robot tcp://127.0.0.1:5 --exercise elbow-flexion-slow --out /tmp/never");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--robot tcp://127.0.0.1:5: not a udp:// address"), std::string::npos) << r.err;
  const CliRun s = run("robot-server --listen 10.0.0.300");
  EXPECT_EQ(s.exit_code, 2);
  EXPECT_NE(s.err.find("is not an IPv4 address"), std::string::npos) << s.err;
}

// A server's truth log is a dataset of its own: checked and summarised like any, refused by
// `replay` (there is no session in it) with the way to use it, and its folder is never one that
// holds something already.
TEST(LiveSession, ATruthLogIsNoSessionAndItsFolderIsNeverOverwritten) {
  const std::string dir = fresh_dir("truth_log");
  std::filesystem::create_directories(dir + "/used");
  std::ofstream(dir + "/used/keep.txt") << "keep\n";
  const CliRun refused = run("robot-server --quiet --duration 0.2 --port " + std::to_string(free_port()) +
                             " --truth " + dir + "/used");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("--truth"), std::string::npos) << refused.err;
  EXPECT_EQ(slurp(dir + "/used/keep.txt"), "keep\n");

  const CliRun server = run("robot-server --quiet --duration 0.3 --port " + std::to_string(free_port()) +
                            " --truth " + dir + "/log");
  ASSERT_EQ(server.exit_code, 0) << server.err;
  EXPECT_EQ(run("dataset check " + dir + "/log").exit_code, 0);
  const CliRun info = run("dataset info " + dir + "/log");
  EXPECT_NE(info.out.find("robot-server"), std::string::npos) << info.out;
  const CliRun replay = run("replay " + dir + "/log --out " + dir + "/replay");
  EXPECT_EQ(replay.exit_code, 2);
  EXPECT_NE(replay.err.find("exoservo dataset add-truth RECORDING"), std::string::npos) << replay.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/replay"));
}

}  // namespace
}  // namespace exoservo
