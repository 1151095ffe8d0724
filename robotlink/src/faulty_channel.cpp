#include "exoservo/robotlink/faulty_channel.hpp"

#include <cstring>

namespace exoservo::robotlink {

FaultyChannel::FaultyChannel(Channel& inner, const core::Clock& clock, LinkFaults faults, std::uint64_t seed)
    : inner_(inner), clock_(clock), faults_(faults), rng_(seed) {}

void FaultyChannel::hold(const Endpoint& to, const std::uint8_t* data, std::size_t size, double release) noexcept {
  if (held_count_ == kHeld || size > kMaxDatagram) {
    ++counts_.lost;  // more held back than a real link would buffer
    return;
  }
  Held& h = held_[held_count_++];
  std::memcpy(h.bytes.data(), data, size);
  h.size = size;
  h.to = to;
  h.release = release;
}

// In the order they were held (a delay keeps the order; only `reorder` swaps).
void FaultyChannel::release_due() noexcept {
  const double now = clock_.now();
  std::size_t kept = 0;
  for (std::size_t i = 0; i < held_count_; ++i) {
    if (held_[i].release <= now) {
      inner_.send(held_[i].to, held_[i].bytes.data(), held_[i].size);
    } else {
      if (kept != i) held_[kept] = held_[i];
      ++kept;
    }
  }
  held_count_ = kept;
}

bool FaultyChannel::send(const Endpoint& to, const std::uint8_t* data, std::size_t size) noexcept {
  release_due();
  const double now = clock_.now();
  ++counts_.sent;
  if (faults_.cut_at >= 0.0 && now >= faults_.cut_at) {
    ++counts_.cut;
    return true;  // the sender believes it sent: nothing tells a UDP sender otherwise
  }
  if (faults_.burst_start >= 0.0 && now >= faults_.burst_start && burst_left_ < 0) {
    burst_left_ = faults_.burst_length;
  }
  if (burst_left_ > 0) {
    --burst_left_;
    ++counts_.lost;
    return true;
  }
  if (chance(faults_.loss)) {
    ++counts_.lost;
    return true;
  }
  std::array<std::uint8_t, kMaxDatagram> bytes;
  if (size > bytes.size()) return false;
  std::memcpy(bytes.data(), data, size);
  if (chance(faults_.corrupt) && size > 0) {
    const std::uint64_t bit = rng_() % (size * 8);
    bytes[bit / 8] = static_cast<std::uint8_t>(bytes[bit / 8] ^ (1u << (bit % 8)));
    ++counts_.corrupted;
  }
  const int copies = chance(faults_.duplicate) ? 2 : 1;
  counts_.duplicated += static_cast<std::uint64_t>(copies - 1);
  for (int c = 0; c < copies; ++c) {
    if (now >= faults_.delay_start && now < faults_.delay_end && faults_.delay > 0.0) {
      ++counts_.delayed;
      hold(to, bytes.data(), size, now + faults_.delay);
    } else if (holding_for_reorder_) {
      inner_.send(to, bytes.data(), size);  // the next one overtakes the held one
      inner_.send(reorder_slot_.to, reorder_slot_.bytes.data(), reorder_slot_.size);
      holding_for_reorder_ = false;
    } else if (chance(faults_.reorder)) {
      ++counts_.reordered;
      std::memcpy(reorder_slot_.bytes.data(), bytes.data(), size);
      reorder_slot_.size = size;
      reorder_slot_.to = to;
      holding_for_reorder_ = true;
    } else {
      inner_.send(to, bytes.data(), size);
    }
  }
  return true;
}

std::size_t FaultyChannel::receive(std::uint8_t* buffer, std::size_t capacity, Endpoint& from) noexcept {
  release_due();
  return inner_.receive(buffer, capacity, from);
}

}  // namespace exoservo::robotlink
