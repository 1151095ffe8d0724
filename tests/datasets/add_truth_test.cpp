// dataset add-truth: a robot server's truth log, on its own clock, put on a live run's recording
// tick by tick. The expected row for each tick is found here by arithmetic on how the log was
// made (its rows at known robot times), not by the search add_truth does; and every refusal
// leaves the recording as it was.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "exoservo/core/error.hpp"
#include "exoservo/datasets/add_truth.hpp"
#include "exoservo/datasets/reader.hpp"
#include "exoservo/datasets/writer.hpp"

namespace exoservo::datasets::add_truth_tests {  // its own: one unity batch with dataset_test.cpp
namespace {

namespace fs = std::filesystem;

constexpr double kTick = 0.0005;            // both sides' cycle, s
constexpr double kOffset = 0.9731234;       // the robot's clock minus the loop's, s
constexpr int kTicks = 2000;                // one second of the run
constexpr int kLogRows = 6000;              // three seconds of the server, around the run

std::string fresh_dir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/add_truth_" + name + "_" + std::to_string(getpid());
  fs::remove_all(dir);
  return dir;
}

// The arm's true motion, on the robot's clock.
Vector7 motion(double t_robot) {
  Vector7 q;
  for (int j = 0; j < 7; ++j) q[j] = 0.3 * j + 0.2 * std::sin(2.0 * t_robot + j);
  return q;
}

// The server's i-th cycle: not in step with the loop's, and each up to 0.3 ms late (a server on a
// virtual machine), so that the nearest row is sometimes the one before a tick, sometimes after.
double robot_time(int i) {
  const double golden = 0.6180339887498949 * i;
  return kTick * i + 0.0003 * (golden - std::floor(golden));
}

// The log's row nearest to robot time t, by looking at every candidate around it.
int nearest_row(double t) {
  const int guess = static_cast<int>(std::lround(t / kTick));
  int best = guess;
  for (int i = guess - 2; i <= guess + 2; ++i) {
    if (std::abs(robot_time(i) - t) < std::abs(robot_time(best) - t)) best = i;
  }
  return best;
}

DatasetMeta meta(const std::string& producer) {
  DatasetMeta m;
  m.exoservo_version = "test";
  m.created_utc = "2026-12-17T07:00:00Z";
  m.producer = producer;
  return m;
}

// A run's recording: the encoders (the true motion at the tick's time on the robot's clock) at
// each loop tick, closed with the clock offset the run measured (or none: a recording not closed).
void write_recording(const std::string& dir, const std::string& producer, bool with_offset) {
  WriterConfig config;
  config.wait_when_full = true;
  DatasetWriter w(dir, meta(producer), config);
  for (int k = 0; k < kTicks; ++k) {
    JointRow r;
    r.t_ns = to_ns(kTick * k);
    r.q = motion(kTick * k + kOffset);
    w.joints(r);
    EstimateRow e;
    e.t_ns = r.t_ns;
    w.estimate(e);
  }
  w.close(with_offset ? std::optional<std::int64_t>(to_ns(kOffset)) : std::nullopt);
}

// The server's log: the true state at each of its ticks, from before the run to after it; `bias`
// moves every joint (the log of another arm), `clock_error` puts the motion at other times.
// `gap` leaves the rows of those cycles out (a server stalled, or its writer behind).
void write_log(const std::string& dir, double start_robot_time = 0.0, double bias = 0.0, double clock_error = 0.0,
               std::pair<int, int> gap = {0, 0}) {
  WriterConfig config;
  config.loop = false;
  config.truth = true;
  config.wait_when_full = true;
  DatasetWriter w(dir, meta("robot-server"), config);
  for (int i = 0; i < kLogRows; ++i) {
    if (i >= gap.first && i < gap.second) continue;
    TruthRow r;
    r.t_ns = to_ns(start_robot_time + robot_time(i));
    r.q = motion(start_robot_time + robot_time(i) + clock_error) + Vector7::Constant(bias);
    r.T_cam_tool.translation() = core::Vector3(0.001 * i, 0.0, 1.0);
    r.gamma = {0.25, 0.267, 0.075, 0.0, -0.01};
    w.truth(r);
  }
  w.close();
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string refusal(const std::string& recording, const std::string& log) {
  try {
    add_truth(recording, log);
  } catch (const DatasetError& e) {
    return e.what();
  }
  return "";
}

TEST(AddTruth, EachTickGetsTheLogsRowNearestToItOnTheRobotsClock) {
  const std::string rec = fresh_dir("rec");
  const std::string log = fresh_dir("log");
  write_recording(rec, "run", true);
  write_log(log);
  EXPECT_EQ(read_meta(rec).robot_clock_offset_ns, to_ns(kOffset));

  const AddTruthResult r = add_truth(rec, log);
  EXPECT_EQ(r.rows, static_cast<std::uint64_t>(kTicks));
  EXPECT_DOUBLE_EQ(r.robot_clock_offset_s, from_ns(to_ns(kOffset)));
  // Cycles 0.5 ms apart, each up to 0.3 ms late: a tick is at most 0.4 ms from the nearest; the
  // encoders here are the motion at the tick's own time, so at most 0.4 ms of motion (|q̇| ≤ 0.4
  // rad/s) from it.
  EXPECT_LE(r.largest_time_difference_s, 0.0004 + 1e-9);
  EXPECT_LE(r.joint_difference_max_deg, 0.4 * 0.0004 * 180 / M_PI + 1e-9);

  StreamReader<TruthRow> truth(rec, kTruth);
  TruthRow row;
  int k = 0;
  int before = 0;  // ticks whose nearest row is the one before them: both sides are exercised
  while (truth.next(row)) {
    const int nearest = nearest_row(kTick * k + kOffset);
    before += robot_time(nearest) < kTick * k + kOffset ? 1 : 0;
    EXPECT_EQ(row.t_ns, to_ns(kTick * k)) << "the truth is on the loop's clock, one row per tick";
    EXPECT_EQ(row.q, motion(robot_time(nearest))) << "tick " << k;
    EXPECT_DOUBLE_EQ(row.T_cam_tool.translation().x(), 0.001 * nearest) << "tick " << k;
    EXPECT_EQ(row.gamma[1], 0.267);
    ++k;
  }
  EXPECT_EQ(k, kTicks);
  EXPECT_GT(before, kTicks / 10);
  EXPECT_LT(before, kTicks * 9 / 10);
  const DatasetMeta after = read_meta(rec);
  ASSERT_FALSE(after.streams.empty());
  EXPECT_EQ(after.streams.back().stream, kTruth);
  EXPECT_EQ(after.streams.back().rows, static_cast<std::uint64_t>(kTicks));
  EXPECT_TRUE(check_dataset(rec).ok());

  // Twice: refused, the first truth kept.
  const std::string first = slurp(rec + "/truth/data.csv");
  EXPECT_NE(refusal(rec, log).find("truth/: exists; nothing was overwritten"), std::string::npos);
  EXPECT_EQ(slurp(rec + "/truth/data.csv"), first);
}

// A gap of 20 ms in the log (40 server cycles missing): each tick in it gets the nearest row, and
// the ticks more than 1 ms from any row are counted, as many as arithmetic on the gap says.
TEST(AddTruth, TicksInAGapOfTheLogAreCountedNotHidden) {
  const std::string rec = fresh_dir("gap_rec");
  const std::string log = fresh_dir("gap_log");
  write_recording(rec, "run", true);
  const int first = 2400, last = 2440;  // robot time 1.2–1.22 s: within the run's ticks
  write_log(log, 0.0, 0.0, 0.0, {first, last});
  const AddTruthResult r = add_truth(rec, log);
  std::uint64_t far = 0;
  for (int k = 0; k < kTicks; ++k) {
    const double target = kTick * k + kOffset;
    double nearest = 1e9;
    for (int i = first - 3; i < last + 3; ++i) {
      if (i < first || i >= last) nearest = std::min(nearest, std::abs(robot_time(i) - target));
    }
    far += nearest > 0.001 + 1e-9 && target > robot_time(first - 3) && target < robot_time(last + 3) ? 1 : 0;
  }
  EXPECT_GT(far, 30u);
  EXPECT_EQ(r.far_ticks, far);
  EXPECT_GE(r.largest_time_difference_s, 0.009);
}

TEST(AddTruth, WhatCannotBeMatchedIsRefusedAndNothingIsWritten) {
  const std::string log = fresh_dir("good_log");
  write_log(log);
  const auto unchanged = [](const std::string& rec, const std::string& meta_before) {
    EXPECT_FALSE(fs::exists(rec + "/truth"));
    EXPECT_FALSE(fs::exists(rec + "/truth.partial"));
    EXPECT_EQ(slurp(rec + "/meta.yaml"), meta_before);
  };

  // A simulator's recording has its own truth; one that did not close has no clock offset.
  const std::string sim = fresh_dir("sim");
  write_recording(sim, "sim", false);
  EXPECT_NE(refusal(sim, log).find("producer is sim, which has the simulator's own truth"), std::string::npos);
  const std::string open = fresh_dir("unclosed");
  write_recording(open, "run", false);
  std::string before = slurp(open + "/meta.yaml");
  EXPECT_NE(refusal(open, log).find("no robot_clock_offset_ns"), std::string::npos);
  unchanged(open, before);

  const std::string rec = fresh_dir("rec2");
  write_recording(rec, "run", true);
  before = slurp(rec + "/meta.yaml");
  // An earlier add-truth interrupted between writing truth/ and counting it in meta.yaml.
  fs::create_directories(rec + "/truth");
  EXPECT_NE(refusal(rec, log).find("an earlier add-truth was interrupted"), std::string::npos);
  fs::remove_all(rec + "/truth");
  // The log as the recording: not a server's.
  EXPECT_NE(refusal(rec, rec).find("a truth log of `exoservo robot-server --truth` is needed"), std::string::npos);
  unchanged(rec, before);
  // Another server session's log: its clock does not reach the run's ticks.
  const std::string late_log = fresh_dir("late_log");
  write_log(late_log, 100.0);
  std::string why = refusal(rec, late_log);
  EXPECT_NE(why.find("the truth log covers the robot's clock from 100.000 s"), std::string::npos) << why;
  unchanged(rec, before);
  // The same motion a tenth of a second out (a clock offset wrong, or another repetition's log).
  const std::string shifted_log = fresh_dir("shifted_log");
  write_log(shifted_log, 0.0, 0.0, 0.1);
  why = refusal(rec, shifted_log);
  EXPECT_NE(why.find("differ from"), std::string::npos) << why;
  unchanged(rec, before);
  // Another arm's log, on the right clock: the joints do not match the encoders.
  const std::string other_arm = fresh_dir("other_arm");
  write_log(other_arm, 0.0, 0.02);
  why = refusal(rec, other_arm);
  EXPECT_NE(why.find("differ from"), std::string::npos) << why;
  EXPECT_NE(why.find("° on 5 % of the ticks"), std::string::npos) << why;
  unchanged(rec, before);
}

TEST(AddTruth, OnlyARunsRecordingHasARobotClockOffsetInWholeNanoseconds) {
  const std::string dir = fresh_dir("meta");
  write_recording(dir, "run", true);
  const std::string text = slurp(dir + "/meta.yaml");
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    t.replace(t.find(from), from.size(), to);
    std::ofstream(dir + "/meta.yaml", std::ios::trunc) << t;
    try {
      read_meta(dir);
    } catch (const DatasetError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(with("producer: run", "producer: sim").find("only a live run's recording"), std::string::npos);
  EXPECT_NE(with("robot_clock_offset_ns: 973123400", "robot_clock_offset_ns: 973123400.5").find("whole nanoseconds"),
            std::string::npos);
}

}  // namespace
}  // namespace exoservo::datasets::add_truth_tests
