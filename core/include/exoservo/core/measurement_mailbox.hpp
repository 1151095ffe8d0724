// The loop's mailbox: the one place where the camera side (a simulated rig on the loop's thread,
// or capture and tracker threads in a live run) and the control loop meet. Both directions carry
// fixed-size values and are lock-free single-producer/single-consumer, so neither side can block
// the other and the loop never allocates:
//   camera → loop: every pose measurement, in arrival order (a bounded queue; a measurement that
//                  finds it full is counted and dropped, never waited for);
//   loop → camera: the loop's newest predicted hand pose, the tracker's prior (a latest-value
//                  channel: the tracker wants the newest prediction, not a backlog of old ones).
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>

#include "exoservo/core/pose_measurement.hpp"

namespace exoservo::core {

/// What the loop predicts of the hand, for the tracker (its region of interest and pose guess).
struct PosePrior {
  /// A prediction older than this (on the loop's clock, when the tracker takes the frame) does not
  /// steer the tracker, s: every tracker feeding a loop (the simulated rig, the replay, the live
  /// camera).
  static constexpr double kMaxAge = 0.1;
  double t = 0.0;                                ///< loop time of the prediction, s
  Isometry3 T_cam_tool = Isometry3::Identity();  ///< predicted hand (tool = bundle) pose, camera frame
};

/// The prior a tracker may use at `now` (the loop's clock when it takes the frame, not the frame's
/// stamp): the prediction while it is at most PosePrior::kMaxAge old, else none (a loop that has
/// stopped publishing would steer the region of interest to where the hand was). The one rule of
/// every tracker feeding a loop: the simulated rig, the replay, the live camera, the camera-only
/// replay (whose prior is its last pose).
inline std::optional<Isometry3> fresh_prior(const std::optional<PosePrior>& prior, double now) noexcept {
  if (prior && now - prior->t <= PosePrior::kMaxAge) {
    return prior->T_cam_tool;
  }
  return std::nullopt;
}

class MeasurementMailbox {
 public:
  /// Measurements the queue holds: at 30 Hz the loop drains it every 0.5 ms, so 32 is a second of
  /// frames behind a loop that stopped draining.
  static constexpr std::size_t kCapacity = 32;

  MeasurementMailbox();
  ~MeasurementMailbox();
  MeasurementMailbox(const MeasurementMailbox&) = delete;
  MeasurementMailbox& operator=(const MeasurementMailbox&) = delete;

  // The camera side (one thread).
  /// Hands a measurement to the loop; false (and counted) when the queue is full.
  bool post(const PoseMeasurement& m) noexcept;
  /// The newest prior the loop has published, if any.
  std::optional<PosePrior> prior() noexcept;

  // The loop side (one thread).
  /// The oldest measurement not yet taken; false when there is none.
  bool take(PoseMeasurement& m) noexcept;
  /// Publishes the loop's newest prediction (overwrites an unread one).
  void publish(const PosePrior& prior) noexcept;

  /// Measurements lost to a full queue.
  std::uint64_t dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }

 private:
  struct Queue;  // boost::lockfree::spsc_queue, kept out of this header
  std::unique_ptr<Queue> queue_;
  std::atomic<std::uint64_t> dropped_{0};
  // The prior as a triple buffer: the writer fills the slot neither side holds and swaps it into
  // `latest_`; the reader swaps `latest_` with its own. Bit 2 of latest_ marks "new since read".
  // Boost.Lockfree has no latest-value register; this is the textbook one (three slots, one
  // atomic exchange per side), tested under two threads in tests/core/mailbox_test.cpp.
  std::array<PosePrior, 3> slots_{};
  std::atomic<unsigned> latest_{1};
  unsigned writer_slot_ = 0;
  unsigned reader_slot_ = 2;
  bool has_prior_ = false;
};

}  // namespace exoservo::core
