#include "exoservo/control/session_loop.hpp"

#include <algorithm>
#include <chrono>

namespace exoservo::control {

LoopStats run_session_loop(SessionTick& tick, SessionIo io, std::int64_t max_ticks, const Progress& progress) {
  LoopStats stats;
  stats.tick_us.reserve(static_cast<std::size_t>(std::max<std::int64_t>(max_ticks, 0)));
  const std::int64_t report_every = std::max<std::int64_t>(1, max_ticks / 200);
  TickRecord record;
  const auto wall_start = std::chrono::steady_clock::now();
  for (std::int64_t k = 0; k < max_ticks; ++k) {
    const double t = io.clock.now();
    const auto t0 = std::chrono::steady_clock::now();
    tick(t, io.driver, io.mailbox, io.recorder, record);
    io.recorder.record(record);
    const auto t1 = std::chrono::steady_clock::now();
    stats.tick_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    stats.ticks = k + 1;
    stats.end_time = t;
    const bool go_on = io.pacer.await_next_tick(record);
    if (progress && k % report_every == 0) {
      // The task's own progress (pauses hold it), or the ticks' where a caller knows its count
      // (a replay's rows).
      progress(std::max(tick.progress(t), static_cast<double>(k) / static_cast<double>(max_ticks)));
    }
    if (!go_on || tick.finished(t)) {
      break;
    }
  }
  stats.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (progress) {
    progress(1.0);
  }
  return stats;
}

}  // namespace exoservo::control
