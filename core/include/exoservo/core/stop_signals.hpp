// SIGINT and SIGTERM as a request to stop, for the live commands (`run`, `robot-server`): while a
// StopSignals lives, either signal sets a lock-free flag that the loop polls between ticks, so the
// stop goes through the loop's own controlled sequence instead of killing the process mid-tick.
#pragma once

#include <atomic>
#include <csignal>

namespace exoservo::core {

class StopSignals {
 public:
  StopSignals();   ///< installs the handlers and clears the flag
  ~StopSignals();  ///< restores the handlers that were there before
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  /// Set by the signals (and by request()); read by the loop.
  static const std::atomic<bool>& flag() noexcept;
  static bool requested() noexcept { return flag().load(std::memory_order_relaxed); }
  /// What a signal does, for callers that stop a session from code (tests).
  static void request() noexcept;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

}  // namespace exoservo::core
