// Reading a dataset: validating and streaming (a 20-minute session is read row by row, never held
// in memory). Every error names the file, the line and the column.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "exoservo/datasets/format.hpp"
#include "exoservo/datasets/meta.hpp"

namespace exoservo::datasets {

/// One stream read row by row. Throws DatasetError on a malformed row or time going backwards;
/// a last line cut off mid-write ends the stream and is reported by truncated_tail().
template <typename Row>
class StreamReader {
 public:
  StreamReader(const std::string& dir, const char* stream);
  ~StreamReader();
  StreamReader(StreamReader&&) noexcept;
  bool next(Row& row);
  /// The first row at or after t_ns, the rows before it skipped with only their timestamps read
  /// (which must still not decrease); false at the end. For a stream read at a few instants only
  /// (a replay scores against truth/ at the camera's capture times).
  bool next_at_or_after(std::int64_t t_ns, Row& row);
  bool truncated_tail() const noexcept;
  std::size_t line() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A camera row: the image's capture time, its file (under cam0/data/) and sequence number.
struct CameraRow {
  std::int64_t t_ns = 0;
  std::string filename;
  std::uint64_t sequence = 0;
};

extern template class StreamReader<JointRow>;
extern template class StreamReader<MeasurementRow>;
extern template class StreamReader<EventRow>;
extern template class StreamReader<TruthRow>;
extern template class StreamReader<CameraRow>;
extern template class StreamReader<EstimateRow>;

/// The complete rows of a stream (lines ended by a newline, header not counted), without parsing
/// them: a replay's length before it starts. 0 when the stream is absent.
std::uint64_t count_rows(const std::string& dir, const char* stream);

/// Which streams a dataset has (joints, measurements and events always; truth and cam0 if written).
bool has_stream(const std::string& dir, const char* stream);

struct StreamSummary {
  std::string stream;
  std::uint64_t rows = 0;
  std::int64_t first_ns = 0;
  std::int64_t last_ns = 0;
  double rate_hz = 0.0;        ///< rows over the span
  std::uint64_t gaps = 0;      ///< intervals longer than three times the median interval
  double largest_gap_s = 0.0;
  std::uint64_t dropped = 0;   ///< what the writer counted as lost (meta.yaml)
  std::uint64_t bytes = 0;     ///< data.csv plus, for cam0, the images
  bool truncated_tail = false;
};

struct DatasetSummary {
  DatasetMeta meta;
  std::vector<StreamSummary> streams;
  double duration_s = 0.0;  ///< first to last joint row (a camera-only dataset: frame; a truth log: truth row)
  std::uint64_t bytes = 0;
};

/// Reads the whole dataset once (row by row) and summarises it. Throws DatasetError on the first
/// problem (`dataset check` lists them all instead).
DatasetSummary summarise(const std::string& dir);

struct CheckResult {
  std::vector<std::string> problems;  ///< each makes the dataset unusable as it is
  std::vector<std::string> notes;     ///< tolerated: a truncated tail, an incomplete recording
  bool ok() const noexcept { return problems.empty(); }
};

/// Schema, monotonic time per stream, every image present and decodable, truncated tails.
CheckResult check_dataset(const std::string& dir);

/// The hand's pose in the camera frame in the TUM format (`t tx ty tz qx qy qz qw`, t in s), as
/// measured (valid measurements at their capture time) or, with `truth`, the simulator's truth.
/// Writes `path` atomically; throws DatasetError when there is nothing to export.
void export_tum(const std::string& dir, const std::string& path, bool truth);

}  // namespace exoservo::datasets
