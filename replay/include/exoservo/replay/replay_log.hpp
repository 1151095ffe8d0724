// log.csv of a replay (report/README.md): γ̂ replayed and recorded, and the sent torque's
// difference, at the session's log rate. Its exact numbers take as long to print as a twentieth of
// a replay without images, so they are printed while the replay runs, on a thread of their own
// (write_behind.hpp), the loop handing over a block of rows now and then.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "exoservo/replay/write_behind.hpp"

namespace exoservo::replay {

class ReplayLog {
 public:
  /// `rows` is how many rows to make room for (the text is printed in place).
  explicit ReplayLog(std::size_t rows);
  /// One row: the tick's time, γ̂ replayed (5) and recorded (5), the sent torque's difference.
  void add(double t, const std::array<double, 10>& gamma, double torque_difference);
  /// The whole text, header first. Nothing may be added after it.
  std::string finish();

 private:
  struct Row {
    double t = 0.0;
    std::array<double, 10> gamma{};
    double torque_difference = 0.0;
  };
  static constexpr std::size_t kRowsPerBlock = 512;

  std::vector<Row> block_;
  std::string text_;                     ///< the printing thread's until finish()
  WriteBehind<std::vector<Row>> behind_;  ///< last: its thread prints into text_
};

}  // namespace exoservo::replay
