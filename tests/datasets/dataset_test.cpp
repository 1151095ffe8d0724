// The dataset format: what a writer writes reads back exactly; a recording killed with SIGKILL
// leaves every complete row and image readable; bad input is refused naming file, line, column.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "exoservo/core/error.hpp"
#include "exoservo/datasets/reader.hpp"
#include "exoservo/datasets/writer.hpp"

namespace exoservo::datasets {
namespace {

namespace fs = std::filesystem;

std::string fresh_dir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/dataset_" + name + "_" + std::to_string(getpid());
  fs::remove_all(dir);
  return dir;
}

DatasetMeta meta() {
  DatasetMeta m;
  m.exoservo_version = "test";
  m.created_utc = "2026-12-15T07:00:00Z";
  m.producer = "sim";
  m.files = {{"exercise", "name: test\n"}};
  return m;
}

JointRow joint_row(int k) {
  JointRow r;
  r.t_ns = 500000LL * k;
  for (int j = 0; j < 7; ++j) {
    r.q[j] = 0.1 * j + 1e-3 * k + 1.0 / 3.0;  // full-precision values: the text must keep every bit
    r.dq[j] = -0.01 * k * j;
    r.tau_command[j] = std::sin(0.01 * k + j);
    r.tau_sent[j] = std::cos(0.01 * k - j);
  }
  r.supervisor = k < 10 ? SupervisorState::kRunning : SupervisorState::kHolding;
  r.fresh = k % 4 != 3;  // a live link's stale ticks
  return r;
}

MeasurementRow measurement_row(int k) {
  MeasurementRow r;
  r.t_arrival_ns = 33000000LL * k + 75000000LL;
  core::PoseMeasurement& m = r.measurement;
  m.t_capture = 0.033 * k;
  m.sequence = static_cast<std::uint64_t>(k);
  m.status = k % 3 == 2 ? core::MeasurementStatus::kNoTags : core::MeasurementStatus::kValid;
  m.T_cam_tag.translation() = core::Vector3(0.1 * k, -0.2, 0.9);
  m.T_cam_tag.linear() = Eigen::AngleAxisd(0.1 * k, core::Vector3(1, 2, 3).normalized()).toRotationMatrix();
  m.reprojection_error_px = 0.25;
  m.decision_margin = 80.5;
  m.ambiguity_ratio = 3.5;
  m.tag_count = 2;
  m.used_roi = k % 2 == 1;
  return r;
}

vision::Image image(int k) {
  vision::Image im;
  im.width = 32;
  im.height = 24;
  im.channels = 1;
  im.data.resize(32 * 24);
  for (std::size_t i = 0; i < im.data.size(); ++i) {
    im.data[i] = static_cast<std::uint8_t>((i * 7 + static_cast<std::size_t>(k)) % 251);
  }
  return im;
}

WriterConfig full_config() {
  WriterConfig c;
  c.truth = true;
  c.images = true;
  c.wait_when_full = true;
  return c;
}

TEST(Dataset, WhatTheWriterWritesReadsBackExactly) {
  const std::string dir = fresh_dir("roundtrip");
  constexpr int kRows = 3000;  // over 1 MiB of joint rows
  {
    DatasetWriter w(dir, meta(), full_config());
    for (int k = 0; k < kRows; ++k) {
      ASSERT_TRUE(w.joints(joint_row(k)));
    }
    for (int k = 0; k < 30; ++k) {
      ASSERT_TRUE(w.measurement(measurement_row(k)));
      ASSERT_TRUE(w.frame(to_ns(0.033 * k), static_cast<std::uint64_t>(k), image(k)));
    }
    w.event(make_event(0, "phase", "acquiring, then settling"));  // the comma is replaced
    TruthRow t;
    t.t_ns = 42;
    t.q = Vector7::Constant(0.5);
    t.T_cam_tool = measurement_row(3).measurement.T_cam_tag;
    t.gamma = {0.25, 0.267, 0.075, 0.0, -0.01};
    w.truth(t);
    EstimateRow est;
    est.t_ns = 7;
    est.gamma = {0.25 + 1e-12, 0.267, 1.0 / 3.0, -0.0, 2e-300};
    w.estimate(est);
    w.close();
    const WriterStats s = w.stats();
    EXPECT_EQ(s.joints, static_cast<std::uint64_t>(kRows));
    EXPECT_EQ(s.images, 30u);
    EXPECT_EQ(s.joints_dropped + s.images_dropped + s.measurements_dropped, 0u);
  }
  const DatasetMeta m = read_meta(dir);
  EXPECT_TRUE(m.complete);
  ASSERT_EQ(m.files.size(), 1u);
  EXPECT_EQ(m.files[0].second, "name: test\n");

  StreamReader<JointRow> joints(dir, kJoints);
  JointRow row;
  int k = 0;
  while (joints.next(row)) {
    const JointRow expected = joint_row(k++);
    EXPECT_EQ(row.t_ns, expected.t_ns);
    EXPECT_EQ(row.q, expected.q);
    EXPECT_EQ(row.dq, expected.dq);
    EXPECT_EQ(row.tau_command, expected.tau_command);
    EXPECT_EQ(row.tau_sent, expected.tau_sent);
    EXPECT_EQ(row.supervisor, expected.supervisor);
    EXPECT_EQ(row.fresh, expected.fresh);
  }
  EXPECT_EQ(k, kRows);
  // Counted without parsing, across the counter's 1 MiB reads.
  ASSERT_GT(std::filesystem::file_size(dir + "/joints/data.csv"), std::uintmax_t{1} << 20);
  EXPECT_EQ(count_rows(dir, kJoints), static_cast<std::uint64_t>(kRows));
  EXPECT_EQ(count_rows(dir, kMeasurements), 30u);
  // Skipping ahead reads only timestamps, and returns the first row at or after the time asked,
  // whole; the end is the end.
  StreamReader<JointRow> skipping(dir, kJoints);
  ASSERT_TRUE(skipping.next_at_or_after(500000LL * 700 + 1, row));
  EXPECT_EQ(row.t_ns, 500000LL * 701);
  EXPECT_EQ(row.q, joint_row(701).q);
  EXPECT_EQ(row.supervisor, joint_row(701).supervisor);
  EXPECT_EQ(skipping.line(), 703u);  // the header, then rows 0…701
  ASSERT_TRUE(skipping.next_at_or_after(500000LL * 701, row));  // not the same row again: the next one
  EXPECT_EQ(row.t_ns, 500000LL * 702);
  EXPECT_FALSE(skipping.next_at_or_after(500000LL * 5000, row));
  StreamReader<MeasurementRow> measurements(dir, kMeasurements);
  MeasurementRow mr;
  k = 0;
  while (measurements.next(mr)) {
    const MeasurementRow expected = measurement_row(k++);
    EXPECT_EQ(mr.t_arrival_ns, expected.t_arrival_ns);
    EXPECT_EQ(to_ns(mr.measurement.t_capture), to_ns(expected.measurement.t_capture));
    EXPECT_EQ(mr.measurement.sequence, expected.measurement.sequence);
    EXPECT_EQ(mr.measurement.reprojection_error_px, expected.measurement.reprojection_error_px);
    EXPECT_EQ(mr.measurement.decision_margin, expected.measurement.decision_margin);
    EXPECT_EQ(mr.measurement.ambiguity_ratio, expected.measurement.ambiguity_ratio);
    EXPECT_EQ(mr.measurement.status, expected.measurement.status);
    EXPECT_EQ(mr.measurement.T_cam_tag.translation(), expected.measurement.T_cam_tag.translation());
    // The rotation goes through a quaternion: equal to rounding.
    EXPECT_LT((mr.measurement.T_cam_tag.linear() - expected.measurement.T_cam_tag.linear()).norm(), 1e-15);
    EXPECT_EQ(mr.measurement.used_roi, expected.measurement.used_roi);
    EXPECT_EQ(mr.measurement.tag_count, 2);
  }
  EXPECT_EQ(k, 30);
  StreamReader<TruthRow> truth(dir, kTruth);
  TruthRow tr;
  ASSERT_TRUE(truth.next(tr));
  EXPECT_EQ(tr.q, Vector7::Constant(0.5));
  EXPECT_EQ(tr.T_cam_tool.translation(), measurement_row(3).measurement.T_cam_tag.translation());
  EXPECT_EQ(tr.gamma[4], -0.01);
  StreamReader<EstimateRow> estimates(dir, kEstimates);
  EstimateRow er;
  ASSERT_TRUE(estimates.next(er));
  EXPECT_EQ(er.gamma[0], 0.25 + 1e-12);
  EXPECT_EQ(er.gamma[2], 1.0 / 3.0);
  EXPECT_EQ(er.gamma[4], 2e-300);
  StreamReader<EventRow> events(dir, kEvents);
  EventRow e;
  ASSERT_TRUE(events.next(e));
  EXPECT_STREQ(e.detail.data(), "acquiring; then settling");
  StreamReader<CameraRow> camera(dir, kCamera);
  CameraRow c;
  ASSERT_TRUE(camera.next(c));
  EXPECT_EQ(vision::load_image(dir + "/cam0/data/" + c.filename).data, image(0).data);  // PNG is lossless

  const CheckResult check = check_dataset(dir);
  EXPECT_TRUE(check.ok()) << (check.problems.empty() ? "" : check.problems.front());
  const DatasetSummary summary = summarise(dir);
  EXPECT_NEAR(summary.streams.front().rate_hz, 2000.0, 1e-6);
  EXPECT_EQ(summary.streams.front().gaps, 0u);
  const std::string tum = dir + "/measured.tum";
  export_tum(dir, tum, false);
  std::ifstream in(tum);
  int lines = 0;
  for (std::string line; std::getline(in, line);) {
    lines += line.empty() || line[0] == '#' ? 0 : 1;
  }
  EXPECT_EQ(lines, 20);  // the valid ones: two in three
  fs::remove_all(dir);
}

// A real recording process, killed mid-write: whatever it had written reads back, the last line
// possibly cut off (reported and skipped), meta.yaml saying it never closed.
TEST(Dataset, ARecordingKilledWithSigkillLeavesEveryCompleteRowAndImageReadable) {
  const std::string dir = fresh_dir("killed");
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    DatasetWriter w(dir, meta(), full_config());
    for (int k = 0;; ++k) {  // until killed
      w.joints(joint_row(k));
      if (k % 66 == 0) {
        w.measurement(measurement_row(k / 66));
        w.frame(to_ns(0.033 * k / 66), static_cast<std::uint64_t>(k / 66), image(k));
      }
      if (k % 20 == 0) {
        std::this_thread::sleep_for(std::chrono::microseconds(200));
      }
    }
  }
  // Kill it once it has written some rows (however slow this build is), mid-stream.
  for (int i = 0; i < 2000; ++i) {
    std::error_code ec;
    if (fs::exists(dir + "/joints/data.csv", ec) && fs::file_size(dir + "/joints/data.csv", ec) > 200000) {
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  const CheckResult check = check_dataset(dir);
  EXPECT_TRUE(check.ok()) << (check.problems.empty() ? "" : check.problems.front());
  ASSERT_FALSE(check.notes.empty());
  EXPECT_NE(check.notes.front().find("complete: false"), std::string::npos);
  const DatasetSummary s = summarise(dir);
  EXPECT_FALSE(s.meta.complete);
  EXPECT_GT(s.streams.front().rows, 100u);
  StreamReader<JointRow> joints(dir, kJoints);
  JointRow row;
  std::int64_t k = 0;
  while (joints.next(row)) {
    ASSERT_EQ(row.q, joint_row(static_cast<int>(k)).q) << "row " << k;
    ++k;
  }
  fs::remove_all(dir);
}

// Writes a small valid dataset and lets `spoil` break it.
template <typename Spoil>
std::string spoiled(const std::string& name, Spoil&& spoil) {
  const std::string dir = fresh_dir(name);
  {
    DatasetWriter w(dir, meta(), full_config());
    for (int k = 0; k < 10; ++k) {
      w.joints(joint_row(k));
    }
    w.frame(0, 0, image(0));
    w.close();
  }
  spoil(dir);
  return dir;
}

void append(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::app);
  out << text;
}

// A joints/ row by hand: its time, 28 zeros, and the last columns as given (supervisor, fresh).
std::string zero_joint_line(std::int64_t t_ns, const std::string& last_columns) {
  std::string row = std::to_string(t_ns);
  for (int i = 0; i < 28; ++i) {
    row += ",0";
  }
  return row + "," + last_columns + "\n";
}

std::string first_problem(const std::string& dir) {
  const CheckResult r = check_dataset(dir);
  return r.problems.empty() ? "" : r.problems.front();
}

// exoservo.dataset/1 (before joints/data.csv's `fresh`) is still read, every tick as fresh: what
// `sim` recorded then was, and a /1 live recording did not say (datasets/README.md).
TEST(Dataset, AnEarlierVersionsRecordingReadsWithEveryTickFresh) {
  const std::string dir = fresh_dir("version1");
  {
    DatasetWriter w(dir, meta(), full_config());
    for (int k = 0; k < 10; ++k) {
      w.joints(joint_row(k));
    }
    w.frame(0, 0, image(0));
    w.close();
  }
  // Made /1 as /1 wrote it: the header and each row without the last column, the meta's version.
  const auto rewrite = [](const std::string& path, const auto& edit) {
    std::ifstream in(path);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    in.close();
    std::ofstream(path, std::ios::trunc) << edit(text);
  };
  rewrite(dir + "/joints/data.csv", [](const std::string& text) {
    std::string out;
    for (std::size_t at = 0, eol = 0; (eol = text.find('\n', at)) != std::string::npos; at = eol + 1) {
      const std::string line = text.substr(at, eol - at);
      out += line.substr(0, line.rfind(',')) + "\n";
    }
    return out;
  });
  rewrite(dir + "/meta.yaml", [](std::string text) {
    return text.replace(text.find("exoservo.dataset/2"), 18, "exoservo.dataset/1");
  });
  EXPECT_EQ(read_meta(dir).format, "exoservo.dataset/1");
  const CheckResult checked = check_dataset(dir);
  EXPECT_TRUE(checked.ok()) << (checked.problems.empty() ? "" : checked.problems.front());
  StreamReader<JointRow> joints(dir, kJoints);
  JointRow row;
  int k = 0;
  while (joints.next(row)) {
    EXPECT_EQ(row.q, joint_row(k++).q);
    EXPECT_TRUE(row.fresh);
  }
  EXPECT_EQ(k, 10);
  // Written back (as add-truth does), it stays /1: its streams are /1's.
  write_meta(dir, read_meta(dir));
  EXPECT_EQ(read_meta(dir).format, "exoservo.dataset/1");
  // A /1 header under a meta.yaml that says /2 is refused by check, naming the file and line.
  rewrite(dir + "/meta.yaml", [](std::string text) {
    return text.replace(text.find("exoservo.dataset/1"), 18, "exoservo.dataset/2");
  });
  const CheckResult mismatched = check_dataset(dir);
  ASSERT_FALSE(mismatched.ok());
  EXPECT_NE(mismatched.problems.front().find("joints/data.csv line 1: the header is exoservo.dataset/1's"),
            std::string::npos)
      << mismatched.problems.front();
}

TEST(Dataset, BadInputIsRefusedNamingTheFileTheLineAndTheColumn) {
  // A field that is not a number.
  std::string dir = spoiled("garbage", [](const std::string& d) {
    std::string row = std::to_string(500000LL * 10);
    for (int i = 0; i < 28; ++i) {
      row += i == 2 ? ",abc" : ",0";
    }
    append(d + "/joints/data.csv", row + ",running,1\n");
  });
  std::string p = first_problem(dir);
  EXPECT_NE(p.find("joints/data.csv line 12, column 4 (q3_rad): 'abc' is not a finite number"), std::string::npos)
      << p;
  // A row with a column missing.
  dir = spoiled("short", [](const std::string& d) { append(d + "/joints/data.csv", "1,2,3\n"); });
  p = first_problem(dir);
  EXPECT_NE(p.find("joints/data.csv line 12: 3 columns, expected 31"), std::string::npos) << p;
  // A tick neither fresh nor repeated.
  dir = spoiled("fresh", [](const std::string& d) {
    append(d + "/joints/data.csv", zero_joint_line(500000LL * 10, "running,yes"));
  });
  p = first_problem(dir);
  EXPECT_NE(p.find("joints/data.csv line 12, column 31 (fresh): 'yes' is not 1"), std::string::npos) << p;
  // Time going backwards.
  dir = spoiled("backwards", [](const std::string& d) {
    append(d + "/joints/data.csv", zero_joint_line(joint_row(1).t_ns, "running,1"));
  });
  p = first_problem(dir);
  EXPECT_NE(p.find("line 12, column 1 (#timestamp [ns]): time goes backwards"), std::string::npos) << p;
  // ... found too where the rows are skipped, not parsed.
  try {
    StreamReader<JointRow> skipping(dir, kJoints);
    JointRow skipped;
    skipping.next_at_or_after(std::int64_t{1} << 60, skipped);
    ADD_FAILURE() << "a skipped row whose time goes backwards was let through";
  } catch (const DatasetError& e) {
    EXPECT_NE(std::string(e.what()).find("line 12, column 1 (#timestamp [ns]): time goes backwards"), std::string::npos)
        << e.what();
  }
  // The same tick twice.
  dir = spoiled("twice", [](const std::string& d) {
    append(d + "/joints/data.csv", zero_joint_line(500000LL * 9, "running,1"));
  });
  p = first_problem(dir);
  EXPECT_NE(p.find("joints/data.csv line 12: the same tick twice"), std::string::npos) << p;
  // A measurement captured after it arrived.
  dir = spoiled("future", [](const std::string& d) {
    append(d + "/measurements/data.csv", "1000,2000,0,valid,0,0,1,0,0,0,1,0.1,80,2,1,full\n");
  });
  p = first_problem(dir);
  EXPECT_NE(p.find("measurements/data.csv line 2: captured after it arrived"), std::string::npos) << p;
  // A missing and a corrupt image.
  dir = spoiled("noimage", [](const std::string& d) { fs::remove(d + "/cam0/data/0.png"); });
  EXPECT_NE(first_problem(dir).find("cam0/data.csv line 2"), std::string::npos) << first_problem(dir);
  dir = spoiled("corrupt", [](const std::string& d) {
    std::ofstream(d + "/cam0/data/0.png", std::ios::trunc) << "not a png";
  });
  EXPECT_NE(first_problem(dir).find("0.png"), std::string::npos) << first_problem(dir);
  // An unknown key and another format version in meta.yaml.
  dir = spoiled("unknownkey", [](const std::string& d) { append(d + "/meta.yaml", "colour: blue\n"); });
  p = first_problem(dir);
  EXPECT_NE(p.find("meta.yaml"), std::string::npos) << p;
  EXPECT_NE(p.find("colour"), std::string::npos) << p;
  dir = spoiled("version", [](const std::string& d) {
    std::ifstream in(d + "/meta.yaml");
    std::string text((std::istreambuf_iterator<char>(in)), {});
    text.replace(text.find("exoservo.dataset/2"), 18, "exoservo.dataset/9");
    std::ofstream(d + "/meta.yaml", std::ios::trunc) << text;
  });
  p = first_problem(dir);
  EXPECT_NE(p.find("exoservo.dataset/2 and exoservo.dataset/1 only"), std::string::npos) << p;
  EXPECT_THROW(read_meta(dir), DatasetError);
  // A complete recording whose meta.yaml miscounts a stream (replay goes by that count), and a
  // count that is not a whole number.
  const auto set_joint_rows = [](const std::string& d, const std::string& rows) {
    std::ifstream in(d + "/meta.yaml");
    std::string text((std::istreambuf_iterator<char>(in)), {});
    const std::size_t from = text.find("joints: {rows: ") + 15;
    text.replace(from, text.find(',', from) - from, rows);
    std::ofstream(d + "/meta.yaml", std::ios::trunc) << text;
  };
  dir = spoiled("miscounted", [&](const std::string& d) { set_joint_rows(d, "12"); });
  p = first_problem(dir);
  EXPECT_NE(p.find("meta.yaml: streams says 12 rows of joints were written, but joints/data.csv holds 10"),
            std::string::npos)
      << p;
  dir = spoiled("fraction", [&](const std::string& d) { set_joint_rows(d, "10.5"); });
  p = first_problem(dir);
  EXPECT_NE(p.find("expected a whole number of rows"), std::string::npos) << p;
  // A truncated tail is tolerated and reported, not an error.
  dir = spoiled("tail", [](const std::string& d) { append(d + "/joints/data.csv", "5000000,0.1,0.2"); });
  const CheckResult tail = check_dataset(dir);
  EXPECT_TRUE(tail.ok());
  ASSERT_FALSE(tail.notes.empty());
  EXPECT_NE(tail.notes.front().find("cut off mid-write"), std::string::npos);
  // A writer never overwrites.
  EXPECT_THROW(DatasetWriter(dir, meta(), full_config()), DatasetError);
  // Nothing to export; an export never overwrites.
  EXPECT_THROW(export_tum(dir, dir + "/x.tum", false), DatasetError);
  EXPECT_FALSE(fs::exists(dir + "/x.tum"));
  EXPECT_FALSE(fs::exists(dir + "/x.tum.partial"));
  std::ofstream(dir + "/y.tum") << "keep\n";
  EXPECT_THROW(export_tum(dir, dir + "/y.tum", true), DatasetError);
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(std::ifstream(dir + "/y.tum").rdbuf())), {}), "keep\n");
  // A writer destroyed without close() (an exception unwound its session) stays incomplete.
  const std::string unwound = fresh_dir("unwound");
  {
    DatasetWriter w(unwound, meta(), full_config());
    w.joints(joint_row(0));
  }
  EXPECT_FALSE(read_meta(unwound).complete);
  EXPECT_TRUE(check_dataset(unwound).ok());
}

}  // namespace
}  // namespace exoservo::datasets
