#include "exoservo/core/statistics.hpp"
#include "exoservo/datasets/add_truth.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

#include "csv.hpp"
#include "exoservo/core/error.hpp"
#include "exoservo/datasets/reader.hpp"

namespace exoservo::datasets {
namespace fs = std::filesystem;
namespace {

// A tick further than this from the log's first or last row is outside it: the log is another
// session's (or the server stopped before the run did). A few robot ticks, so that a log that
// starts or ends within a late server cycle of the recording still covers it.
constexpr std::int64_t kCoverageSlackNs = 5'000'000;

// Above this difference between the log's joint positions and the encoders, at the 95th
// percentile of the ticks, the two are not the same arm (or not on the same clock): it is four
// counts of the coarsest encoder (0.12°, 3072 counts/rev), where the same arm differs by one
// count plus the motion between the state's time and the tick's (0.06° for a 2 rad/s joint over
// one 0.5 ms cycle). A percentile, not the largest: an encoder fault, or a tick the machine
// stalled, may stand out for a few ticks; a wrong log or clock differs wherever the arm moves.
constexpr double kMismatchDeg = 0.5;

// A tick whose nearest row is further than this (two server cycles) fell in a gap of the log:
// the server was late by that much, or its writer dropped rows. Counted and reported.
constexpr std::int64_t kFarNs = 1'000'000;


}  // namespace

AddTruthResult add_truth(const std::string& recording, const std::string& truth_log) {
  DatasetMeta meta = read_meta(recording);
  if (meta.producer != "run") {
    throw DatasetError(recording + ": a recording of `exoservo run` is needed (this one's producer is " +
                       meta.producer + (meta.producer == "sim" ? ", which has the simulator's own truth)" : ")"));
  }
  if (has_stream(recording, kTruth) || fs::exists(recording + "/" + kTruth)) {
    const bool counted = stream_count(meta, kTruth) != nullptr;
    throw DatasetError(recording + "/truth/: exists; nothing was overwritten" +
                       std::string(counted ? ""
                                           : " (meta.yaml does not count it: an earlier add-truth was interrupted "
                                             "after writing it; remove truth/ and add it again)"));
  }
  if (!meta.robot_clock_offset_ns) {
    throw DatasetError(recording + "/meta.yaml: no robot_clock_offset_ns, which `run` writes when the recording "
                       "closes: this recording did not close (complete: " + (meta.complete ? "true" : "false") + ")");
  }
  const DatasetMeta log_meta = read_meta(truth_log);
  if (log_meta.producer != "robot-server") {
    throw DatasetError(truth_log + ": a truth log of `exoservo robot-server --truth` is needed (this one's producer is " +
                       log_meta.producer + ")");
  }
  const std::int64_t offset = *meta.robot_clock_offset_ns;
  AddTruthResult result;
  if (const StreamCount* c = stream_count(log_meta, kTruth)) {
    result.log_rows_dropped = c->dropped;
  }

  // Both streams in time order, one pass: for each tick, the log's row nearest to it on the
  // robot's clock (the pair on either side of it is all that is held).
  StreamReader<JointRow> ticks(recording, kJoints);
  StreamReader<TruthRow> log(truth_log, kTruth);
  TruthRow before, after;
  bool have_before = false;
  bool have_after = log.next(after);
  if (!have_after) {
    throw DatasetError(truth_log + "/truth/data.csv: no rows");
  }
  const std::int64_t log_first = after.t_ns;
  std::int64_t log_last = after.t_ns;

  const fs::path partial = fs::path(recording) / "truth.partial";
  std::error_code ec;
  fs::remove_all(partial, ec);  // a crashed earlier attempt's; never a stream (readers do not look at it)
  fs::create_directories(partial, ec);
  if (ec) {
    throw DatasetError(partial.string() + ": cannot be created (" + ec.message() + ")");
  }
  const std::string partial_csv = (partial / "data.csv").string();
  std::ofstream out(partial_csv, std::ios::trunc | std::ios::binary);
  out << truth_header() << "\n";

  result.robot_clock_offset_s = from_ns(offset);
  std::vector<double> difference_deg;
  std::string buffer;
  JointRow tick;
  try {
    while (ticks.next(tick)) {
      const std::int64_t target = tick.t_ns + offset;
      while (have_after && after.t_ns < target) {
        before = after;
        have_before = true;
        have_after = log.next(after);
        if (have_after) log_last = after.t_ns;
      }
      const bool take_after = have_after && (!have_before || after.t_ns - target <= target - before.t_ns);
      const TruthRow& nearest = take_after ? after : before;
      const std::int64_t distance = std::abs(nearest.t_ns - target);
      if (target < log_first - kCoverageSlackNs || (!have_after && target > log_last + kCoverageSlackNs)) {
        throw DatasetError(fmt::format(
            "{}: the truth log covers the robot's clock from {:.3f} s to {:.3f} s, but the recording's tick at {:.3f} s "
            "(joints/data.csv line {}) is at {:.3f} s on it: the log of another server session, or one stopped "
            "before the run",
            truth_log, from_ns(log_first), from_ns(log_last), from_ns(tick.t_ns), ticks.line(), from_ns(target)));
      }
      result.largest_time_difference_s = std::max(result.largest_time_difference_s, from_ns(distance));
      result.far_ticks += distance > kFarNs ? 1 : 0;
      difference_deg.push_back((nearest.q - tick.q).cwiseAbs().maxCoeff() * 180.0 / M_PI);
      TruthRow row = nearest;
      row.t_ns = tick.t_ns;
      csv::append(buffer, row);
      if (buffer.size() > (std::size_t{1} << 20)) {
        out << buffer;
        buffer.clear();
      }
      ++result.rows;
    }
    out << buffer;
    out.close();
    if (!out) {
      throw DatasetError(partial_csv + ": cannot be written");
    }
    if (result.rows == 0) {
      throw DatasetError(recording + "/joints/data.csv: no ticks to add the truth to");
    }
    result.joint_difference_median_deg = core::median(difference_deg);
    result.joint_difference_p95_deg = core::percentile(difference_deg, 95);
    result.joint_difference_max_deg = *std::max_element(difference_deg.begin(), difference_deg.end());
    if (result.joint_difference_p95_deg > kMismatchDeg) {
      throw DatasetError(fmt::format(
          "{}: its joint positions differ from {}'s encoders by {:.2f}° on 5 % of the ticks (the largest joint each; "
          "at most {:.1f}° for the same arm on the same clock): the log of another session's robot",
          truth_log, recording, result.joint_difference_p95_deg, kMismatchDeg));
    }
  } catch (...) {
    out.close();
    fs::remove_all(partial, ec);
    throw;
  }
  // The stream, then its count: a crash between the two leaves truth/ uncounted, which a second
  // add-truth names.
  fs::rename(partial, fs::path(recording) / kTruth, ec);
  if (ec) {
    fs::remove_all(partial, ec);
    throw DatasetError(recording + "/truth/: cannot be written (" + ec.message() + ")");
  }
  meta.streams.push_back({kTruth, result.rows, 0});
  write_meta(recording, meta);
  return result;
}

}  // namespace exoservo::datasets
