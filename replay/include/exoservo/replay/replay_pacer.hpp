// What drives a replay through the one session loop (docs/architecture.md, "The loop"): the
// recorded encoders as the driver, the recorded times as the clock, and a pacer that, between
// ticks, compares the tick with the recording, runs the tracker again on the images captured at
// this tick (or replays the recorded measurements), and posts each at its recorded arrival. The
// recorded rows and images are read ahead on threads of their own.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "exoservo/control/session_loop.hpp"
#include "exoservo/datasets/reader.hpp"
#include "exoservo/vision/image.hpp"
#include "exoservo/replay/read_ahead.hpp"
#include "exoservo/replay/replay_log.hpp"

namespace exoservo::vision {
class TagTracker;
}

namespace exoservo::replay {

/// A time the format stored in ns, as the loop's clock had it: on the tick grid k·dt when it lies
/// there (virtual time: so a replay reproduces the recording to the bit), else as stored.
double loop_time(std::int64_t ns, double dt);

/// The recorded images, decoded ahead on a thread of their own (PNG decoding costs about as much
/// as the tracking, and the two then overlap).
class FramePrefetcher {
 public:
  explicit FramePrefetcher(const std::string& dataset);
  /// The image captured at capture_ns, if the recording has one (earlier ones are skipped).
  std::optional<vision::Image> at(std::int64_t capture_ns);

 private:
  struct Decoded {
    std::int64_t t_ns = 0;
    vision::Image image;
  };
  ReadAhead<Decoded> ahead_;
};

/// The simulator's truth at each recorded measurement's capture, looked up ahead on a thread of
/// its own: finding it means passing over the 2 kHz truth rows between captures, which took the
/// replay's thread a tenth as long as its ticks (estimators only).
class TruthPrefetcher {
 public:
  TruthPrefetcher(const std::string& dataset, double dt);
  /// The truth at the next measurement's capture, the measurements taken in their file's order
  /// (`capture_ns` is that measurement's, checked): the first truth row at or after it, none where
  /// that is more than a tick later (a gap in truth/) or the truth has ended (a killed
  /// recording's may end before its measurements).
  std::optional<datasets::TruthRow> next(std::int64_t capture_ns);

 private:
  struct AtCapture {
    std::int64_t capture_ns = 0;
    std::optional<datasets::TruthRow> truth;
  };
  ReadAhead<AtCapture> ahead_;
};

/// One recorded tick: the encoders and commands, and the estimators' state after it.
struct RecordedTick {
  datasets::JointRow joints;
  datasets::EstimateRow estimate;
};

/// The recorded ticks, parsed ahead in blocks on a thread of their own: parsing the 2 kHz streams
/// costs about half as much as the tick itself, and the two cores then share the work. A bad row
/// is thrown on the replay's thread when the replay reaches it (nothing is written to --out before
/// the replay ends).
class TickPrefetcher {
 public:
  explicit TickPrefetcher(const std::string& dataset);
  /// The next recorded tick, valid until the next call; nullptr after the last one that has both a
  /// joint and an estimate row.
  const RecordedTick* next();

 private:
  ReadAhead<std::vector<RecordedTick>> ahead_;
  std::vector<RecordedTick> current_;
  std::size_t index_ = 0;
};

class ReplayClock final : public core::Clock {
 public:
  double now() const noexcept override { return t_; }
  void set(double t) noexcept { t_ = t; }

 private:
  double t_ = 0.0;
};

/// The recorded encoders as the loop's driver; what the loop writes is kept for the comparison.
class ReplayDriver final : public core::RobotDriver {
 public:
  core::RobotState read() noexcept override { return state_; }
  void write(const core::Vector7& tau) noexcept override { state_.tau = tau; }
  void set(const datasets::JointRow& row, double t) noexcept {
    state_.t = t;
    state_.q = row.q;
    state_.dq = row.dq;
    state_.fresh = row.fresh;  // a live recording's stale ticks: the observer and supervisor skip them as live
    if (first_) {
      // What the robot applied before the session is not recorded, but the supervisor's soft start
      // sent exactly that at the first tick: the replay starts from the same torque.
      state_.tau = row.tau_sent;
      first_ = false;
    }
  }

 private:
  core::RobotState state_;
  bool first_ = true;
};

/// What a replay found, tick by tick and measurement by measurement.
struct ReplayComparison {
  std::size_t stride = 1;                 ///< the series keep every stride-th tick (the log's rate)
  std::uint64_t tracked_valid = 0;
  std::uint64_t measurements = 0;         ///< reached the loop in the replay
  std::uint64_t valid = 0;
  std::uint64_t frames_tracked = 0;
  std::uint64_t compared = 0;             ///< both valid, replayed against recorded
  std::uint64_t status_differences = 0;
  double max_position_difference_m = 0.0;
  double max_rotation_difference_deg = 0.0;
  double gamma_max_difference_m = 0.0;
  double torque_sq = 0.0;
  std::uint64_t ticks = 0;
  std::vector<double> t, gamma_diff_mm, torque_diff, position_diff_t, position_diff_mm;
  std::vector<std::array<double, 10>> gamma;  ///< replayed (5), recorded (5), every stride-th tick
  std::array<double, 10> gamma_last{};        ///< ... after the last tick
  /// Against the simulator's truth (the true hand pose in the true camera frame, at the tick the
  /// image was captured in), the replayed and the recorded valid measurements.
  struct AgainstTruth {
    std::uint64_t replayed = 0, recorded = 0;
    double replayed_sq = 0.0, recorded_sq = 0.0, replayed_max_m = 0.0, replayed_rotation_max_deg = 0.0;
    std::array<double, 5> gamma_true{};
    bool any = false;
  } truth;

  /// Room for the series of a replay of `replay_ticks` ticks, taken before it starts: growing them
  /// during the replay copied them over and over (a tenth of the pacer's time without images).
  void reserve_series(std::uint64_t replay_ticks) {
    const std::size_t n = static_cast<std::size_t>(replay_ticks) / stride + 1;
    for (std::vector<double>* v : {&t, &gamma_diff_mm, &torque_diff}) {
      v->reserve(n);
    }
    gamma.reserve(n);
  }
};

/// Between ticks: compare the tick with the recording, move the recorded encoders and the clock
/// on, and post the measurements that have arrived by then, the tracker run again on their frames
/// at their arrival, as the rig and a live tracker run it (or the recorded measurements where there
/// is no image or no tracker).
class ReplayPacer final : public control::TickPacer {
 public:
  /// `tracker` nullptr: the recorded measurements are replayed.
  ReplayPacer(const std::string& dataset, double dt, ReplayClock& clock, ReplayDriver& driver,
              core::MeasurementMailbox& mailbox, vision::TagTracker* tracker, ReplayComparison& figures, ReplayLog& log);
  /// Loads the first recorded tick; false when there is none.
  bool start();
  bool await_next_tick(const control::TickRecord& done) override;
  /// Whether the recording has no tick after the last one replayed: false once the loop has run
  /// the count it was given means the streams hold more rows than that count.
  bool recording_ended() const noexcept { return row_ == nullptr; }

 private:
  void compare(const control::TickRecord& done);
  void deliver(std::int64_t now_ns);
  core::PoseMeasurement measure(const datasets::MeasurementRow& recorded);
  void score_against_truth(const core::PoseMeasurement& replayed, const core::PoseMeasurement& recorded,
                           std::int64_t capture_ns);

  std::string dataset_;
  double dt_;
  ReplayClock& clock_;
  ReplayDriver& driver_;
  core::MeasurementMailbox& mailbox_;
  vision::TagTracker* tracker_;
  ReplayComparison& figures_;
  ReplayLog& log_;  ///< the series' rows, printed as they come
  TickPrefetcher ticks_;
  datasets::StreamReader<datasets::MeasurementRow> measurements_;
  std::unique_ptr<FramePrefetcher> frames_;
  bool measurements_done_ = false;
  const RecordedTick* row_ = nullptr;  ///< the tick being replayed, in the prefetcher's block
  std::size_t until_sample_ = 0;       ///< ticks before the series take the next (a division a tick less)
  std::unique_ptr<TruthPrefetcher> truth_;  ///< scoring only
  std::optional<datasets::MeasurementRow> next_;  ///< read, not yet arrived
};

}  // namespace exoservo::replay
