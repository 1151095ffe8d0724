// The one session loop. It owns no clock, robot or camera: it is handed them.
//   sim:    a virtual clock; the simulated plant as the driver; the camera rig posting into the
//           mailbox on the loop's thread; a pacer that steps the plant and the rig between ticks.
//   replay: a virtual clock; the recorded encoders as the driver; the tracker run again on the
//           recorded images (or the recorded measurements) at their arrival (replay/).
//   run:    the wall clock; a robot over the network; camera and tracker threads posting into the
//           mailbox; a pacer that sleeps to the next absolute deadline (live/).
// Each iteration reads the clock, runs the one tick body (session_tick.hpp), hands its record to
// the recorder and lets the pacer bring the next tick. Joint and Cartesian tasks alike.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "exoservo/core/robot_driver.hpp"
#include "exoservo/control/session_tick.hpp"
#include "exoservo/control/tick_record.hpp"
#include "exoservo/core/clock.hpp"
#include "exoservo/core/measurement_mailbox.hpp"

namespace exoservo::control {

/// What happens between two ticks, and so when the next one comes.
class TickPacer {
 public:
  virtual ~TickPacer() = default;
  /// Called after each tick with its record; returns when the next tick is due: true to run it,
  /// false to end the session here (a live run whose stop sequence has ended, or lost its robot).
  virtual bool await_next_tick(const TickRecord& done) = 0;
};

/// Everything a loop is handed.
struct SessionIo {
  const core::Clock& clock;
  core::RobotDriver& driver;
  core::MeasurementMailbox& mailbox;
  Recorder& recorder;
  TickPacer& pacer;
};

struct LoopStats {
  std::int64_t ticks = 0;
  std::vector<double> tick_us;  ///< wall time of each tick body, µs
  double wall_seconds = 0.0;    ///< the whole loop, pacer included
  double end_time = 0.0;        ///< loop time of the last tick, s
};

/// Called now and then with the fraction of max_ticks done (0..1), on the loop's thread between
/// ticks: for virtual time only. A live run passes none and shows its status from another thread.
using Progress = std::function<void(double)>;

/// Runs ticks until the task has finished or max_ticks have run.
LoopStats run_session_loop(SessionTick& tick, SessionIo io, std::int64_t max_ticks, const Progress& progress = {});

}  // namespace exoservo::control
