// The live run's pacer: between two ticks it turns an operator's stop (SIGINT, SIGTERM) or a lost
// robot link into the supervisor's stop sequence, ends the session once that sequence is over,
// and sleeps to the next absolute 2 kHz deadline on CLOCK_MONOTONIC. It measures each tick's
// lateness (how long after its deadline it woke) and publishes a status for the status line.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "exoservo/control/session_loop.hpp"
#include "exoservo/core/clock.hpp"
#include "exoservo/robotlink/robot_client.hpp"

namespace exoservo::live {

/// What the status line shows, written by the control thread, read by another. Each field is a
/// lock-free atomic: the line may mix two ticks, never a torn number.
struct LiveStatus {
  std::atomic<double> t{0.0};
  std::atomic<int> phase{0};   ///< control::SessionPhase
  std::atomic<int> safety{0};  ///< control::SafetyState
  std::atomic<double> error{0.0};       ///< ‖q_ref − q‖ (rad) or ‖x_ref − x̂‖ (m)
  std::atomic<double> torque{0.0};      ///< ‖τ_sent‖, N·m
  std::atomic<double> lateness_max{0.0};  ///< the largest lateness since the line was last drawn, s
  std::atomic<std::uint64_t> stale{0};  ///< ticks without a new state
};

struct LiveLoopLog {
  std::vector<double> lateness;  ///< s after its deadline each tick woke (reserved up front)
  std::uint64_t overruns = 0;    ///< ticks whose body and recording ended after the next deadline
  /// Per tick that took a new state: its robot time minus the tick's time, s (reserved up front).
  /// Its median puts the robot's clock on the loop's (a `robot-server --truth` log, `dataset
  /// add-truth`); its spread is the state's age at the tick, up to a robot tick plus the latency.
  std::vector<double> robot_clock_offset;
  bool operator_stop = false;
  bool link_lost = false;
  bool finished = false;  ///< the exercise ran its whole time
};

/// What ended the session, in metrics.json's words (live.stop_cause): a lost link or the robot's
/// watchdog brake (`robot_braked`) first, whatever came before them; else the first event that
/// stopped the session (a Ctrl-C during a stop the supervisor had begun leaves it the supervisor's).
std::string stop_cause(const LiveLoopLog& f, const control::SafetySupervisor& supervisor, bool robot_braked);

class LivePacer final : public control::TickPacer {
 public:
  /// The exercise ends when the tick says its reference has run (pauses lengthen it), or at the
  /// latest `duration` after `start` (its reference, settling and pause budget), s; a stop
  /// sequence under way runs to its end even past it.
  LivePacer(const core::SteadyClock& clock, double dt, double start, double duration, robotlink::RobotClient& robot,
            control::SessionTick& tick, const std::atomic<bool>& stop_requested, LiveStatus& status,
            std::size_t reserve_ticks);

  bool await_next_tick(const control::TickRecord& done) override;
  const LiveLoopLog& loop_log() const noexcept { return figures_; }

 private:
  const core::SteadyClock& clock_;
  double dt_;
  double start_;
  double duration_;
  std::int64_t k_ = 0;
  std::uint64_t last_sequence_ = 0;
  robotlink::RobotClient& robot_;
  control::SessionTick& tick_;
  const std::atomic<bool>& stop_requested_;
  LiveStatus& status_;
  LiveLoopLog figures_;
};

}  // namespace exoservo::live
