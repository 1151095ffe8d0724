#include "exoservo/core/measurement_mailbox.hpp"

#include <boost/lockfree/spsc_queue.hpp>

namespace exoservo::core {

// Fixed capacity: the ring is inline, so neither push nor pop allocates.
struct MeasurementMailbox::Queue {
  boost::lockfree::spsc_queue<PoseMeasurement, boost::lockfree::capacity<kCapacity>> ring;
};

namespace {
constexpr unsigned kFresh = 4u;  // set in latest_ when the writer has published since the last read
constexpr unsigned kSlot = 3u;
}  // namespace

MeasurementMailbox::MeasurementMailbox() : queue_(std::make_unique<Queue>()) {}
MeasurementMailbox::~MeasurementMailbox() = default;

bool MeasurementMailbox::post(const PoseMeasurement& m) noexcept {
  if (queue_->ring.push(m)) {
    return true;
  }
  dropped_.fetch_add(1, std::memory_order_relaxed);
  return false;
}

bool MeasurementMailbox::take(PoseMeasurement& m) noexcept { return queue_->ring.pop(m); }

void MeasurementMailbox::publish(const PosePrior& prior) noexcept {
  slots_[writer_slot_] = prior;
  // Release: the slot's contents are visible to the reader that acquires this index.
  writer_slot_ = latest_.exchange(writer_slot_ | kFresh, std::memory_order_acq_rel) & kSlot;
}

std::optional<PosePrior> MeasurementMailbox::prior() noexcept {
  if ((latest_.load(std::memory_order_acquire) & kFresh) != 0u) {
    reader_slot_ = latest_.exchange(reader_slot_, std::memory_order_acq_rel) & kSlot;
    has_prior_ = true;
  }
  if (!has_prior_) {
    return std::nullopt;
  }
  return slots_[reader_slot_];
}

}  // namespace exoservo::core
