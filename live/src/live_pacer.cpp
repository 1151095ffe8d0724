#include "exoservo/live/live_pacer.hpp"

#include <algorithm>

namespace exoservo::live {

LivePacer::LivePacer(const core::SteadyClock& clock, double dt, double start, double duration,
                     robotlink::RobotClient& robot,
                     control::SessionTick& tick, const std::atomic<bool>& stop_requested, LiveStatus& status,
                     std::size_t reserve_ticks)
    : clock_(clock), dt_(dt), start_(start), duration_(duration), robot_(robot), tick_(tick), stop_requested_(stop_requested),
      status_(status) {
  figures_.lateness.reserve(reserve_ticks);
  figures_.robot_clock_offset.reserve(reserve_ticks);
}

bool LivePacer::await_next_tick(const control::TickRecord& done) {
  status_.t.store(done.t, std::memory_order_relaxed);
  status_.phase.store(static_cast<int>(done.phase), std::memory_order_relaxed);
  status_.safety.store(static_cast<int>(done.safety), std::memory_order_relaxed);
  const bool cartesian = done.x_ref.allFinite();
  status_.error.store(cartesian ? (done.x_ref - done.x_measured).norm() : (done.q_ref - done.q).norm(),
                      std::memory_order_relaxed);
  status_.torque.store(done.tau_sent.norm(), std::memory_order_relaxed);
  status_.stale.store(robot_.counters().stale_ticks, std::memory_order_relaxed);
  const robotlink::StatePacket& state = robot_.last_state();
  if (state.sequence != last_sequence_ && figures_.robot_clock_offset.size() < figures_.robot_clock_offset.capacity()) {
    last_sequence_ = state.sequence;
    figures_.robot_clock_offset.push_back(state.robot_time - done.t);
  }

  if (stop_requested_.load(std::memory_order_relaxed) && !figures_.operator_stop) {
    figures_.operator_stop = true;
    tick_.request_stop(done.t, control::SafetyEventKind::kOperatorStop);
  }
  if (robot_.link_lost()) {
    // The tick has recorded the stop (SessionTick: the communication watchdog); nothing sent now
    // reaches a robot that has stopped answering, and its own watchdog brakes it. End here.
    figures_.link_lost = true;
    return false;
  }
  if (done.safety == control::SafetyState::kStopped) {
    return false;  // the stop sequence (decelerate, hold) has ended: the caller brakes the robot
  }
  if (done.safety == control::SafetyState::kRunning && (tick_.finished(done.t) || done.t - start_ >= duration_)) {
    figures_.finished = true;  // on the wall clock: ticks may have been late, time was not
    return false;
  }

  ++k_;
  const double deadline = start_ + static_cast<double>(k_) * dt_;
  if (clock_.now() > deadline) {
    ++figures_.overruns;
  }
  clock_.sleep_until(deadline);
  const double late = clock_.now() - deadline;
  if (figures_.lateness.size() < figures_.lateness.capacity()) {
    figures_.lateness.push_back(late);
  }
  if (late > status_.lateness_max.load(std::memory_order_relaxed)) {
    status_.lateness_max.store(late, std::memory_order_relaxed);
  }
  return true;
}

// What ended the session: a lost link or the robot's watchdog brake first, whatever came before
// them (the robot is then not under this controller: what an operator must know first); else the
// first event that stopped the session, so that a Ctrl-C during a stop the supervisor had already
// begun (its hold) does not make the stop the operator's.
std::string stop_cause(const LiveLoopLog& f, const control::SafetySupervisor& supervisor, bool robot_braked) {
  if (f.link_lost) return "the robot's state stopped arriving";
  if (robot_braked) return "the robot's watchdog braked it";
  for (std::size_t i = 0; i < supervisor.event_count(); ++i) {
    const control::SafetyEventKind kind = supervisor.event(i).kind;
    if (control::stops_session(kind)) {
      return kind == control::SafetyEventKind::kOperatorStop ? "operator stop (SIGINT/SIGTERM)" : "the safety supervisor";
    }
  }
  if (f.operator_stop) return "operator stop (SIGINT/SIGTERM)";
  return f.finished ? "the exercise finished" : "the session's tick limit";
}

}  // namespace exoservo::live
