#include "exoservo/replay/replay_log.hpp"

#include "exoservo/core/number_text.hpp"

namespace exoservo::replay {
namespace {

constexpr const char* kHeader =
    "t_s,gamma_d_e_m,gamma_d_w_m,gamma_tool_x_m,gamma_tool_y_m,gamma_tool_z_m,recorded_gamma_d_e_m,"
    "recorded_gamma_d_w_m,recorded_gamma_tool_x_m,recorded_gamma_tool_y_m,recorded_gamma_tool_z_m,"
    "tau_sent_difference_nm\n";

}  // namespace

ReplayLog::ReplayLog(std::size_t rows)
    : text_(kHeader), behind_([this](std::vector<Row>& block) {
        for (const Row& row : block) {
          core::append_fixed(text_, row.t, 6);
          for (double g : row.gamma) {  // exact: the replayed and recorded traces compared to the bit
            text_ += ',';
            core::append_number(text_, g);
          }
          text_ += ',';
          core::append_significant(text_, row.torque_difference, 9);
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

}  // namespace exoservo::replay
