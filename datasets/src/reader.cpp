#include "exoservo/datasets/reader.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <type_traits>

#include "csv.hpp"
#include "exoservo/core/error.hpp"
#include "exoservo/vision/image.hpp"

namespace exoservo::datasets {
namespace {

namespace fs = std::filesystem;

std::string header_of(const char* stream) {
  const std::string s = stream;
  if (s == kJoints) return joints_header();
  if (s == kMeasurements) return measurements_header();
  if (s == kEvents) return events_header();
  if (s == kTruth) return truth_header();
  if (s == kEstimates) return estimates_header();
  return camera_header();
}

template <typename Row>
Row parse(const csv::Reader& r);
template <>
JointRow parse(const csv::Reader& r) { return csv::parse_joint(r); }
template <>
MeasurementRow parse(const csv::Reader& r) { return csv::parse_measurement(r); }
template <>
EventRow parse(const csv::Reader& r) { return csv::parse_event(r); }
template <>
TruthRow parse(const csv::Reader& r) { return csv::parse_truth(r); }
template <>
EstimateRow parse(const csv::Reader& r) { return csv::parse_estimate(r); }
template <>
CameraRow parse(const csv::Reader& r) {
  CameraRow row;
  row.t_ns = r.integer(0);
  row.filename = std::string(r.text(1));
  if (row.filename.empty() || row.filename.find('/') != std::string::npos) {
    r.fail(1, "'" + row.filename + "' is not a file name under cam0/data/");
  }
  const std::int64_t sequence = r.integer(2);
  if (sequence < 0) {
    r.fail(2, "a sequence number is not negative");
  }
  row.sequence = static_cast<std::uint64_t>(sequence);
  return row;
}

std::int64_t time_of(const JointRow& r) { return r.t_ns; }
std::int64_t time_of(const MeasurementRow& r) { return r.t_arrival_ns; }
std::int64_t time_of(const EventRow& r) { return r.t_ns; }
std::int64_t time_of(const TruthRow& r) { return r.t_ns; }
std::int64_t time_of(const CameraRow& r) { return r.t_ns; }
std::int64_t time_of(const EstimateRow& r) { return r.t_ns; }

std::uint64_t file_size(const std::string& path) {
  std::error_code ec;
  const auto n = fs::file_size(path, ec);
  return ec ? 0 : static_cast<std::uint64_t>(n);
}

template <typename Row>
StreamSummary summarise_stream(const std::string& dir, const char* stream, const DatasetMeta& meta) {
  StreamSummary s;
  s.stream = stream;
  StreamReader<Row> reader(dir, stream);
  Row row;
  std::vector<std::int64_t> intervals;
  std::int64_t last = 0;
  while (reader.next(row)) {
    const std::int64_t t = time_of(row);
    if (s.rows == 0) {
      s.first_ns = t;
    } else {
      intervals.push_back(t - last);
    }
    last = t;
    ++s.rows;
    if constexpr (std::is_same_v<Row, CameraRow>) {
      s.bytes += file_size(dir + "/" + kCamera + "/data/" + row.filename);
    }
  }
  s.last_ns = last;
  s.truncated_tail = reader.truncated_tail();
  s.bytes += file_size(dir + "/" + stream + "/data.csv");
  if (s.rows > 1 && s.last_ns > s.first_ns) {
    s.rate_hz = static_cast<double>(s.rows - 1) / from_ns(s.last_ns - s.first_ns);
    std::vector<std::int64_t> sorted = intervals;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
    const std::int64_t median = sorted[sorted.size() / 2];
    for (std::int64_t dt : intervals) {
      if (median > 0 && dt > 3 * median) {
        ++s.gaps;
        s.largest_gap_s = std::max(s.largest_gap_s, from_ns(dt));
      }
    }
  }
  if (const StreamCount* c = stream_count(meta, stream)) {
    s.dropped = c->dropped;
  }
  return s;
}

}  // namespace

template <typename Row>
struct StreamReader<Row>::Impl {
  csv::Reader reader;
  std::int64_t last_ns = 0;
  bool first = true;
  // The row's time: never before the last one's.
  void advance(std::int64_t t) {
    if (!first && t < last_ns) {
      reader.fail(0, "time goes backwards (" + std::to_string(t) + " ns after " + std::to_string(last_ns) + " ns)");
    }
    first = false;
    last_ns = t;
  }
  Impl(const std::string& dir, const char* stream)
      : reader(dir + "/" + stream + "/data.csv", fs::path(dir).filename().string() + "/" + stream + "/data.csv",
               header_of(stream), std::string(stream) == kJoints ? joints_header_v1() : std::string()) {}
};

template <typename Row>
StreamReader<Row>::StreamReader(const std::string& dir, const char* stream)
    : impl_(std::make_unique<Impl>(dir, stream)) {}
template <typename Row>
StreamReader<Row>::~StreamReader() = default;
template <typename Row>
StreamReader<Row>::StreamReader(StreamReader&&) noexcept = default;

template <typename Row>
bool StreamReader<Row>::next(Row& row) {
  Impl& d = *impl_;
  if (!d.reader.next()) {
    return false;
  }
  row = parse<Row>(d.reader);
  d.advance(time_of(row));
  return true;
}

template <typename Row>
bool StreamReader<Row>::next_at_or_after(std::int64_t t_ns, Row& row) {
  Impl& d = *impl_;
  for (;;) {
    if (!d.reader.next_unsplit()) {
      return false;
    }
    const std::int64_t t = d.reader.integer(0);
    d.advance(t);
    if (t >= t_ns) {
      d.reader.split();
      row = parse<Row>(d.reader);
      return true;
    }
  }
}

template <typename Row>
bool StreamReader<Row>::truncated_tail() const noexcept {
  return impl_->reader.truncated_tail();
}
template <typename Row>
std::size_t StreamReader<Row>::line() const noexcept {
  return impl_->reader.line();
}

template class StreamReader<JointRow>;
template class StreamReader<MeasurementRow>;
template class StreamReader<EventRow>;
template class StreamReader<TruthRow>;
template class StreamReader<CameraRow>;
template class StreamReader<EstimateRow>;

std::uint64_t count_rows(const std::string& dir, const char* stream) {
  std::ifstream in(dir + "/" + stream + "/data.csv", std::ios::binary);
  std::vector<char> buffer(std::size_t{1} << 20);
  std::uint64_t lines = 0;
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    // memchr from row to row (the C library's vector search): std::count here is a byte loop,
    // a sixth of the speed on rows of hundreds of characters.
    const char* p = buffer.data();
    const char* const end = p + in.gcount();
    while ((p = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)))) != nullptr) {
      ++lines;
      ++p;
    }
  }
  return lines > 0 ? lines - 1 : 0;
}

bool has_stream(const std::string& dir, const char* stream) {
  return fs::exists(dir + "/" + stream + "/data.csv");
}

namespace {

bool required(const DatasetMeta& meta, const char* stream) {
  for (const char* s : required_streams(meta.producer)) {
    if (std::string(s) == stream) {
      return true;
    }
  }
  return false;
}

std::string missing_stream(const std::string& dir, const DatasetMeta& meta, const char* stream) {
  return fs::path(dir).filename().string() + "/" + stream + "/data.csv: missing (a dataset produced by `" +
         meta.producer + "` has it)";
}

// Every stream the dataset has, in the format's order, handed to `visit` with its row type.
template <typename Visit>
void for_each_stream(const std::string& dir, const DatasetMeta& meta, Visit&& visit,
                     const std::function<void(const std::string&)>& missing) {
  const auto one = [&](auto tag, const char* stream) {
    if (has_stream(dir, stream)) {
      visit(tag, stream);
    } else if (required(meta, stream)) {
      missing(missing_stream(dir, meta, stream));
    }
  };
  one(JointRow{}, kJoints);
  one(MeasurementRow{}, kMeasurements);
  one(EventRow{}, kEvents);
  one(TruthRow{}, kTruth);
  one(EstimateRow{}, kEstimates);
  one(CameraRow{}, kCamera);
}

}  // namespace

DatasetSummary summarise(const std::string& dir) {
  DatasetSummary out;
  out.meta = read_meta(dir);
  for_each_stream(
      dir, out.meta,
      [&](auto tag, const char* stream) {
        out.streams.push_back(summarise_stream<decltype(tag)>(dir, stream, out.meta));
      },
      [](const std::string& problem) { throw DatasetError(problem); });
  // The session's span: its ticks, for a camera-only dataset its frames, for a truth log its rows.
  const auto span_of = [&](const char* stream) -> const StreamSummary* {
    for (const StreamSummary& s : out.streams) {
      if (s.stream == stream && s.rows > 0) {
        return &s;
      }
    }
    return nullptr;
  };
  const StreamSummary* span = span_of(kJoints) != nullptr   ? span_of(kJoints)
                              : span_of(kCamera) != nullptr ? span_of(kCamera)
                                                            : span_of(kTruth);
  out.duration_s = span != nullptr ? from_ns(span->last_ns - span->first_ns) : 0.0;
  out.bytes = file_size(dir + "/meta.yaml");
  for (const StreamSummary& s : out.streams) {
    out.bytes += s.bytes;
  }
  return out;
}

namespace {

template <typename Row>
void check_stream(const std::string& dir, const char* stream, const DatasetMeta& meta, CheckResult& result) {
  try {
    StreamReader<Row> reader(dir, stream);
    Row row;
    std::uint64_t rows = 0;
    std::int64_t last_tick = 0;
    while (reader.next(row)) {
      const std::string where = std::string(stream) + "/data.csv line " + std::to_string(reader.line());
      if constexpr (std::is_same_v<Row, JointRow> || std::is_same_v<Row, EstimateRow>) {
        if (rows > 0 && time_of(row) == last_tick) {
          result.problems.push_back(where + ": the same tick twice (" + std::to_string(last_tick) + " ns)");
        }
        last_tick = time_of(row);
      }
      if constexpr (std::is_same_v<Row, MeasurementRow>) {
        if (to_ns(row.measurement.t_capture) > row.t_arrival_ns) {
          result.problems.push_back(where + ": captured after it arrived");
        }
      }
      ++rows;
      if constexpr (std::is_same_v<Row, CameraRow>) {
        const std::string image = dir + "/" + kCamera + "/data/" + row.filename;
        try {
          const vision::Image decoded = vision::load_image(image);
          (void)decoded;
        } catch (const Error& e) {
          result.problems.push_back(std::string(kCamera) + "/data.csv line " + std::to_string(reader.line()) + ": " +
                                    e.what());
        }
      }
    }
    if (reader.truncated_tail()) {
      result.notes.push_back(std::string(stream) + "/data.csv: its last line was cut off mid-write (line " +
                             std::to_string(reader.line()) + "), skipped; " + std::to_string(rows) +
                             " complete rows read");
    }
    // A recording that closed cleanly counted what it wrote (and replay goes by that count).
    const StreamCount* written = meta.complete ? stream_count(meta, stream) : nullptr;
    if (written != nullptr && written->rows != rows) {
      result.problems.push_back("meta.yaml: streams says " + std::to_string(written->rows) + " rows of " + stream +
                                " were written, but " + stream + "/data.csv holds " + std::to_string(rows));
    }
  } catch (const DatasetError& e) {
    result.problems.emplace_back(e.what());
  }
}

}  // namespace

CheckResult check_dataset(const std::string& dir) {
  CheckResult result;
  DatasetMeta meta;
  try {
    meta = read_meta(dir);
  } catch (const DatasetError& e) {
    result.problems.emplace_back(e.what());
    return result;
  }
  if (!meta.complete) {
    result.notes.push_back("meta.yaml: complete: false — the recording did not close cleanly (killed or crashed)");
  }
  // The reader takes either version's joints header; check that it is the one meta.yaml names.
  if (std::ifstream joints(dir + "/" + kJoints + "/data.csv"); joints) {
    std::string header;
    std::getline(joints, header);
    const std::string expected = meta.format == kFormatV1 ? joints_header_v1() : joints_header();
    if (header != expected && (header == joints_header() || header == joints_header_v1())) {
      result.problems.push_back(fs::path(dir).filename().string() + "/joints/data.csv line 1: the header is " +
                                (header == joints_header() ? kFormat : kFormatV1) + "'s, but meta.yaml says " +
                                meta.format);
    }
  }
  for_each_stream(
      dir, meta, [&](auto tag, const char* stream) { check_stream<decltype(tag)>(dir, stream, meta, result); },
      [&](const std::string& problem) { result.problems.push_back(problem); });
  for (const StreamCount& c : meta.streams) {
    if (c.dropped > 0) {
      result.notes.push_back(c.stream + ": " + std::to_string(c.dropped) + " rows the writer could not keep up with");
    }
  }
  return result;
}

void export_tum(const std::string& dir, const std::string& path, bool truth) {
  if (fs::exists(path)) {
    throw DatasetError(path + ": exists; nothing was overwritten (choose another file)");
  }
  if (truth && !has_stream(dir, kTruth)) {
    throw DatasetError(dir + ": no truth/ (a simulator's recording has it; a live run's gets it from robot-server --truth with exoservo dataset add-truth)");
  }
  if (!truth && !has_stream(dir, kMeasurements)) {
    throw DatasetError(dir + ": no measurements/ (a camera-only dataset: `exoservo replay` tracks its images and "
                       "writes the poses to its log.csv)");
  }
  // Streamed row by row into a temporary file beside `path`, renamed when complete: a 20-minute
  // session's truth is never held in memory, and a failed export leaves nothing under `path`.
  const std::string temp = path + ".partial";
  std::ofstream out(temp, std::ios::trunc);
  if (!out) {
    throw DatasetError(path + ": cannot be written");
  }
  out << "# exoservo dataset " << fs::path(dir).filename().string() << ": the hand in the camera frame, "
      << (truth ? "true" : "as measured") << "\n# t tx ty tz qx qy qz qw\n";
  std::uint64_t rows = 0;
  const auto put = [&](double t, const Isometry3& T) {
    const core::Quaternion q(T.linear());
    char buf[256];
    std::snprintf(buf, sizeof buf, "%.9f %.9f %.9f %.9f %.9f %.9f %.9f %.9f\n", t, T.translation().x(),
                  T.translation().y(), T.translation().z(), q.x(), q.y(), q.z(), q.w());
    out << buf;
    ++rows;
  };
  try {
    if (truth) {
      StreamReader<TruthRow> reader(dir, kTruth);
      TruthRow row;
      while (reader.next(row)) {
        put(from_ns(row.t_ns), row.T_cam_tool);
      }
    } else {
      StreamReader<MeasurementRow> reader(dir, kMeasurements);
      MeasurementRow row;
      while (reader.next(row)) {
        if (row.measurement.valid()) {
          put(row.measurement.t_capture, row.measurement.T_cam_tag);
        }
      }
    }
  } catch (...) {
    out.close();
    fs::remove(temp);
    throw;
  }
  out.close();
  if (rows == 0 || !out) {
    fs::remove(temp);
    throw DatasetError(rows == 0 ? dir + ": no " + (truth ? "truth rows" : "valid measurement") + " to export"
                                 : path + ": cannot be written");
  }
  std::error_code ec;
  fs::rename(temp, path, ec);
  if (ec) {
    fs::remove(temp);
    throw DatasetError(path + ": cannot be written (" + ec.message() + ")");
  }
}

}  // namespace exoservo::datasets
