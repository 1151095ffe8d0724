// CSV rows of the dataset streams: formatting (the writer's thread) and a streaming, validating
// reader whose every error names the file, the line and the column. Private to datasets.
#pragma once

#include <cstdint>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "exoservo/datasets/format.hpp"

namespace exoservo::datasets::csv {

/// Appends one row and its newline (full precision: the shortest text that reads back exactly).
void append(std::string& out, const JointRow& r);
void append(std::string& out, const MeasurementRow& r);
void append(std::string& out, const EventRow& r);
void append(std::string& out, const TruthRow& r);
void append(std::string& out, const EstimateRow& r);

class Reader {
 public:
  /// Opens `path` (shown in messages as `name`) and checks its header. Throws DatasetError when
  /// the file is missing or its header is neither `current` nor `earlier` (an earlier version's,
  /// still read; empty: none). columns() tells which it was.
  Reader(const std::string& path, std::string name, const std::string& current, const std::string& earlier = {});
  /// Reads the next complete row; false at the end. A last line without its newline (a recording
  /// killed mid-write) is not returned: truncated_tail() says so.
  bool next();
  /// Reads the next complete row but delimits only its first column (a row being skipped: its
  /// timestamp is all that is read); split() delimits the rest.
  bool next_unsplit();
  void split();
  bool truncated_tail() const noexcept { return truncated_tail_; }
  std::size_t line() const noexcept { return line_; }
  const std::string& name() const noexcept { return name_; }
  std::size_t columns() const noexcept { return headers_.size(); }

  // Fields of the current row, by 0-based column; errors name file, line and column.
  double number(std::size_t column) const;
  std::int64_t integer(std::size_t column) const;
  std::string_view text(std::size_t column) const;
  [[noreturn]] void fail(std::size_t column, const std::string& what) const;

 private:
  std::ifstream in_;
  std::string name_;
  std::vector<std::string> headers_;
  std::string line_text_;
  std::vector<std::string_view> fields_;
  std::size_t line_ = 1;  // the header is line 1
  bool truncated_tail_ = false;
};

JointRow parse_joint(const Reader& r);
MeasurementRow parse_measurement(const Reader& r);
EventRow parse_event(const Reader& r);
TruthRow parse_truth(const Reader& r);
EstimateRow parse_estimate(const Reader& r);

}  // namespace exoservo::datasets::csv
