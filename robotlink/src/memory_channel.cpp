#include "exoservo/robotlink/memory_channel.hpp"

#include <algorithm>
#include <cstring>

namespace exoservo::robotlink {

std::pair<std::unique_ptr<MemoryChannel>, std::unique_ptr<MemoryChannel>> MemoryChannel::pair() {
  std::unique_ptr<MemoryChannel> a(new MemoryChannel({kLoopback, 1}));
  std::unique_ptr<MemoryChannel> b(new MemoryChannel({kLoopback, 2}));
  a->peer_ = b.get();
  b->peer_ = a.get();
  return {std::move(a), std::move(b)};
}

bool MemoryChannel::send(const Endpoint& to, const std::uint8_t* data, std::size_t size) noexcept {
  if (to != peer_->self_) {
    return true;  // sent, to an address where nothing listens (as UDP)
  }
  if (peer_->count_ == kCapacity || size > kMaxDatagram) {
    return false;
  }
  Datagram& d = peer_->inbox_[(peer_->head_ + peer_->count_) % kCapacity];
  std::memcpy(d.bytes.data(), data, size);
  d.size = size;
  d.from = self_;
  ++peer_->count_;
  return true;
}

std::size_t MemoryChannel::receive(std::uint8_t* buffer, std::size_t capacity, Endpoint& from) noexcept {
  if (count_ == 0) {
    return 0;
  }
  const Datagram& d = inbox_[head_];
  head_ = (head_ + 1) % kCapacity;
  --count_;
  const std::size_t n = std::min(capacity, d.size);
  std::memcpy(buffer, d.bytes.data(), n);
  from = d.from;
  return n;
}

bool MemoryChannel::wait(double) noexcept { return count_ > 0; }

}  // namespace exoservo::robotlink
