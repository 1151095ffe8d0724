#include "replay_log.hpp"

#include <fmt/format.h>

#include <charconv>
#include <iterator>

#include "exoservo/core/number_text.hpp"

namespace exoservo::apps {
namespace {

constexpr const char* kHeader =
    "t_s,gamma_d_e_m,gamma_d_w_m,gamma_tool_x_m,gamma_tool_y_m,gamma_tool_z_m,recorded_gamma_d_e_m,"
    "recorded_gamma_d_w_m,recorded_gamma_tool_x_m,recorded_gamma_tool_y_m,recorded_gamma_tool_z_m,"
    "tau_sent_difference_nm\n";

// std::to_chars with a precision prints what printf's %.6f and %.9g print, in half fmt's time.
void append(std::string& csv, double v, std::chars_format format, int precision) {
  char text[64];
  const std::to_chars_result r = std::to_chars(text, text + sizeof text, v, format, precision);
  if (r.ec == std::errc()) {
    csv.append(text, r.ptr);
  } else {  // a fixed-point number of more than 56 digits (none a session writes)
    fmt::format_to(std::back_inserter(csv), format == std::chars_format::fixed ? "{:.{}f}" : "{:.{}g}", v, precision);
  }
}

}  // namespace

ReplayLog::ReplayLog(std::size_t rows)
    : text_(kHeader), behind_([this](std::vector<Row>& block) {
        for (const Row& row : block) {
          append(text_, row.t, std::chars_format::fixed, 6);
          for (double g : row.gamma) {  // exact: the replayed and recorded traces compared to the bit
            text_ += ',';
            core::append_number(text_, g);
          }
          text_ += ',';
          append(text_, row.torque_difference, std::chars_format::general, 9);
          text_ += '\n';
        }
      }) {
  // At most 24 characters a number and 12 numbers a row: room for all of it at once (growing a
  // text of megabytes as it is printed copies it over and over).
  text_.reserve(text_.size() + rows * 12 * 25);
  block_.reserve(kRowsPerBlock);
}

void ReplayLog::add(double t, const std::array<double, 10>& gamma, double torque_difference) {
  block_.push_back({t, gamma, torque_difference});
  if (block_.size() == kRowsPerBlock) {
    behind_.hand(std::move(block_));
    block_ = {};
    block_.reserve(kRowsPerBlock);
  }
}

std::string ReplayLog::finish() {
  if (!block_.empty()) {
    behind_.hand(std::move(block_));
    block_ = {};
  }
  behind_.finish();
  return std::move(text_);
}

}  // namespace exoservo::apps
