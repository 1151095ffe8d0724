#include "csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "exoservo/core/error.hpp"
#include "exoservo/core/number_text.hpp"

namespace exoservo::datasets::csv {
namespace {

// The writer formats 70 numbers a tick at 2 kHz: the shortest exact text, not snprintf's %.17g.
void put(std::string& out, double v) {
  out += ',';
  core::append_number(out, v);
}

void put(std::string& out, std::int64_t v) {
  out += ',';
  out += std::to_string(v);
}

void put7(std::string& out, const Vector7& v) {
  for (int j = 0; j < core::kDof; ++j) {
    put(out, v[j]);
  }
}

void put_pose(std::string& out, const Isometry3& T) {
  const core::Quaternion q(T.linear());
  for (int i = 0; i < 3; ++i) {
    put(out, T.translation()[i]);
  }
  put(out, q.x());
  put(out, q.y());
  put(out, q.z());
  put(out, q.w());
}

constexpr core::MeasurementStatus kStatuses[] = {
    core::MeasurementStatus::kValid,        core::MeasurementStatus::kNoTags,   core::MeasurementStatus::kAmbiguous,
    core::MeasurementStatus::kRotationJump, core::MeasurementStatus::kHighReprojection,
    core::MeasurementStatus::kBadFrame,     core::MeasurementStatus::kDropped};

Vector7 read7(const Reader& r, std::size_t first) {
  Vector7 v;
  for (int j = 0; j < core::kDof; ++j) {
    v[j] = r.number(first + static_cast<std::size_t>(j));
  }
  return v;
}

Isometry3 read_pose(const Reader& r, std::size_t first) {
  Isometry3 T = Isometry3::Identity();
  T.translation() = core::Vector3(r.number(first), r.number(first + 1), r.number(first + 2));
  const core::Quaternion q(r.number(first + 6), r.number(first + 3), r.number(first + 4), r.number(first + 5));
  if (std::abs(q.norm() - 1.0) > 1e-6) {
    r.fail(first + 3, "the quaternion is not of unit length");
  }
  T.linear() = q.normalized().toRotationMatrix();
  return T;
}

}  // namespace

void append(std::string& out, const JointRow& r) {
  out += std::to_string(r.t_ns);
  put7(out, r.q);
  put7(out, r.dq);
  put7(out, r.tau_command);
  put7(out, r.tau_sent);
  out += ',';
  out += to_string(r.supervisor);
  out += r.fresh ? ",1\n" : ",0\n";
}

void append(std::string& out, const MeasurementRow& r) {
  const core::PoseMeasurement& m = r.measurement;
  out += std::to_string(r.t_arrival_ns);
  put(out, to_ns(m.t_capture));
  put(out, static_cast<std::int64_t>(m.sequence));
  out += ',';
  out += status_word(m.status);
  put_pose(out, m.T_cam_tag);
  put(out, m.reprojection_error_px);
  put(out, m.decision_margin);
  put(out, m.ambiguity_ratio);
  put(out, static_cast<std::int64_t>(m.tag_count));
  out += m.used_roi ? ",roi\n" : ",full\n";
}

void append(std::string& out, const EventRow& r) {
  out += std::to_string(r.t_ns);
  out += ',';
  out += r.kind.data();
  out += ',';
  out += r.detail.data();
  out += '\n';
}

void append(std::string& out, const TruthRow& r) {
  out += std::to_string(r.t_ns);
  put7(out, r.q);
  put_pose(out, r.T_cam_tool);
  for (double g : r.gamma) {
    put(out, g);
  }
  out += '\n';
}

void append(std::string& out, const EstimateRow& r) {
  out += std::to_string(r.t_ns);
  for (double g : r.gamma) {
    put(out, g);
  }
  out += '\n';
}


Reader::Reader(const std::string& path, std::string name, const std::string& current, const std::string& earlier)
    : in_(path), name_(std::move(name)) {
  if (!in_) {
    throw DatasetError(name_ + ": missing (cannot open " + path + ")");
  }
  std::string first;
  if (!std::getline(in_, first)) {
    throw DatasetError(name_ + ": empty (no header line)");
  }
  if (first != current && (earlier.empty() || first != earlier)) {
    throw DatasetError(name_ + " line 1: the header is not " + std::string(kFormat) + "'s:\n  found    " + first +
                       "\n  expected " + current + (earlier.empty() ? "" : "\n  (or " + std::string(kFormatV1) + "'s " + earlier + ")"));
  }
  const std::string& header = first;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= header.size(); ++i) {
    if (i == header.size() || header[i] == ',') {
      headers_.push_back(header.substr(start, i - start));
      start = i + 1;
    }
  }
}

bool Reader::next() {
  if (!next_unsplit()) {
    return false;
  }
  split();
  return true;
}

bool Reader::next_unsplit() {
  if (!std::getline(in_, line_text_)) {
    return false;
  }
  ++line_;
  if (in_.eof()) {  // the last line had no newline: cut off mid-write
    truncated_tail_ = !line_text_.empty();
    return false;
  }
  fields_.clear();
  fields_.emplace_back(line_text_.data(), std::min(line_text_.find(','), line_text_.size()));
  return true;
}

void Reader::split() {
  fields_.clear();
  std::size_t start = 0;
  for (std::size_t i = 0; i <= line_text_.size(); ++i) {
    if (i == line_text_.size() || line_text_[i] == ',') {
      fields_.emplace_back(line_text_.data() + start, i - start);
      start = i + 1;
    }
  }
  if (fields_.size() != headers_.size()) {
    throw DatasetError(name_ + " line " + std::to_string(line_) + ": " + std::to_string(fields_.size()) +
                       " columns, expected " + std::to_string(headers_.size()));
  }
}

void Reader::fail(std::size_t column, const std::string& what) const {
  throw DatasetError(name_ + " line " + std::to_string(line_) + ", column " + std::to_string(column + 1) + " (" +
                     headers_[column] + "): " + what);
}

std::string_view Reader::text(std::size_t column) const { return fields_[column]; }

// std::from_chars: no locale, no copy, exact round trip of what put() writes (a replay parses 60 numbers a tick).
double Reader::number(std::size_t column) const {
  const std::string_view field = fields_[column];
  double v = 0.0;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
  if (field.empty() || ec != std::errc() || end != field.data() + field.size() || !std::isfinite(v)) {
    fail(column, "'" + std::string(field) + "' is not a finite number");
  }
  return v;
}

std::int64_t Reader::integer(std::size_t column) const {
  const std::string_view field = fields_[column];
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
  if (field.empty() || ec != std::errc() || end != field.data() + field.size()) {
    fail(column, "'" + std::string(field) + "' is not an integer");
  }
  return v;
}

JointRow parse_joint(const Reader& r) {
  JointRow row;
  row.t_ns = r.integer(0);
  row.q = read7(r, 1);
  row.dq = read7(r, 8);
  row.tau_command = read7(r, 15);
  row.tau_sent = read7(r, 22);
  const std::string_view s = r.text(29);
  bool known = false;
  for (SupervisorState state : {SupervisorState::kRunning, SupervisorState::kHolding, SupervisorState::kBraking,
                               SupervisorState::kStopped}) {
    if (s == to_string(state)) {
      row.supervisor = state;
      known = true;
    }
  }
  if (!known) {
    r.fail(29, "'" + std::string(s) + "' is not a supervisor state (running, holding, braking, stopped)");
  }
  if (r.columns() > 30) {  // /2's `fresh`; a /1 recording's ticks read as fresh
    const std::string_view f = r.text(30);
    if (f != "1" && f != "0") {
      r.fail(30, "'" + std::string(f) + "' is not 1 (a new state) or 0 (the last one repeated)");
    }
    row.fresh = f == "1";
  }
  return row;
}

MeasurementRow parse_measurement(const Reader& r) {
  MeasurementRow row;
  core::PoseMeasurement& m = row.measurement;
  row.t_arrival_ns = r.integer(0);
  m.t_capture = from_ns(r.integer(1));
  const std::int64_t sequence = r.integer(2);
  if (sequence < 0) {
    r.fail(2, "a sequence number is not negative");
  }
  m.sequence = static_cast<std::uint64_t>(sequence);
  const std::string_view status = r.text(3);
  bool known = false;
  for (core::MeasurementStatus s : kStatuses) {
    if (status == status_word(s)) {
      m.status = s;
      known = true;
    }
  }
  if (!known) {
    r.fail(3, "'" + std::string(status) + "' is not a tracker status");
  }
  m.T_cam_tag = read_pose(r, 4);
  m.reprojection_error_px = r.number(11);
  m.decision_margin = r.number(12);
  m.ambiguity_ratio = r.number(13);
  const std::int64_t tags = r.integer(14);
  if (tags < 0 || tags > core::PoseMeasurement::kMaxTags) {
    r.fail(14, "a tag count is 0 to " + std::to_string(core::PoseMeasurement::kMaxTags));
  }
  m.tag_count = static_cast<int>(tags);
  const std::string_view roi = r.text(15);
  if (roi != "roi" && roi != "full") {
    r.fail(15, "'" + std::string(roi) + "' is neither roi nor full");
  }
  m.used_roi = roi == "roi";
  return row;
}

EventRow parse_event(const Reader& r) {
  const std::string kind(r.text(1));
  const std::string detail(r.text(2));
  return make_event(r.integer(0), kind.c_str(), detail.c_str());
}

TruthRow parse_truth(const Reader& r) {
  TruthRow row;
  row.t_ns = r.integer(0);
  row.q = read7(r, 1);
  row.T_cam_tool = read_pose(r, 8);
  for (std::size_t i = 0; i < row.gamma.size(); ++i) {
    row.gamma[i] = r.number(15 + i);
  }
  return row;
}

EstimateRow parse_estimate(const Reader& r) {
  EstimateRow row;
  row.t_ns = r.integer(0);
  for (std::size_t i = 0; i < row.gamma.size(); ++i) {
    row.gamma[i] = r.number(1 + i);
  }
  return row;
}

}  // namespace exoservo::datasets::csv
