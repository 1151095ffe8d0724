// WriteBehind (replay/write_behind.hpp), which prints a replay's log.csv while the loop runs:
// every value handed over is consumed once and in order, finish() waits for all of them and passes
// on what the consumer threw, and a WriteBehind dropped without finish() ends its thread.
#include "exoservo/replay/write_behind.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "exoservo/replay/replay_log.hpp"

namespace exoservo::replay {
namespace {

TEST(WriteBehind, EveryValueIsConsumedOnceInOrderBeforeFinishReturns) {
  std::vector<int> seen;  // the consumer's until finish()
  WriteBehind<std::vector<int>> behind([&seen](std::vector<int>& block) {
    std::this_thread::sleep_for(std::chrono::microseconds(50));  // slower than the hand-overs
    seen.insert(seen.end(), block.begin(), block.end());
  });
  int next = 0;
  for (int b = 0; b < 200; ++b) {
    std::vector<int> block;
    for (int i = 0; i < 7; ++i) {
      block.push_back(next++);
    }
    behind.hand(std::move(block));
  }
  behind.finish();
  ASSERT_EQ(seen.size(), 1400u);
  for (int i = 0; i < 1400; ++i) {
    ASSERT_EQ(seen[static_cast<std::size_t>(i)], i);
  }
}

TEST(WriteBehind, FinishPassesOnWhatTheConsumerThrew) {
  int consumed = 0;
  WriteBehind<int> behind([&consumed](int& v) {
    if (v == 3) {
      throw std::runtime_error("disk full");
    }
    ++consumed;
  });
  for (int v = 0; v < 6; ++v) {
    behind.hand(int(v));
  }
  EXPECT_THROW(
      {
        try {
          behind.finish();
        } catch (const std::runtime_error& e) {
          EXPECT_STREQ(e.what(), "disk full");
          throw;
        }
      },
      std::runtime_error);
  EXPECT_EQ(consumed, 3) << "nothing after the failure is consumed";
}

TEST(WriteBehind, DroppedWithoutFinishItEndsItsThread) {
  int consumed = 0;
  {
    WriteBehind<int> behind([&consumed](int&) { ++consumed; });
    behind.hand(1);
    behind.hand(2);
  }  // joins: this returns only once the thread has ended
  EXPECT_EQ(consumed, 2);
}

// The log's text: its header, then one row per add() in order, with the exact numbers.
TEST(ReplayLog, PrintsEveryRowInOrderWithItsExactNumbers) {
  ReplayLog log(3000);
  std::array<double, 10> gamma{};
  for (int k = 0; k < 1500; ++k) {  // two blocks of 512 handed over, and 476 rows at finish()
    gamma[0] = 0.25 + 1e-17 * k;
    gamma[9] = 0.1 * k;
    log.add(0.002 * k, gamma, 1.0 / (k + 1));
  }
  const std::string text = log.finish();
  std::size_t lines = 0;
  for (char c : text) {
    lines += c == '\n' ? 1 : 0;
  }
  EXPECT_EQ(lines, 1501u);
  EXPECT_EQ(text.rfind("t_s,gamma_d_e_m,", 0), 0u);
  EXPECT_NE(text.find("\n0.000000,0.25,0,0,0,0,0,0,0,0,0,1\n"), std::string::npos);
  // Row 1499: t 2.998, γ̂ 0.25 + 1.499e-14 exactly as 0.2500000000000150 reads back, 149.9 as the
  // double 0.1 · 1499 is, and 1/1500 to nine digits.
  const std::string last = text.substr(text.rfind('\n', text.size() - 2) + 1);
  EXPECT_EQ(last.substr(0, last.find(',')), "2.998000");
  EXPECT_EQ(std::stod(last.substr(last.find(',') + 1)), 0.25 + 1e-17 * 1499);
  const std::string before_torque = last.substr(0, last.rfind(','));
  EXPECT_EQ(std::stod(before_torque.substr(before_torque.rfind(',') + 1)), 0.1 * 1499);
  EXPECT_EQ(last.substr(last.rfind(',') + 1), "0.000666666667\n");
}

}  // namespace
}  // namespace exoservo::replay
