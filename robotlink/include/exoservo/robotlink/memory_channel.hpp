// Two channel ends joined in memory: what one sends, the other receives, in order, with nothing
// lost unless its inbox (kCapacity datagrams) is full. For tests and the fault matrix, which run
// both sides of the protocol on one thread in virtual time. Real-time safe (fixed storage).
#pragma once

#include <array>
#include <memory>

#include "exoservo/robotlink/channel.hpp"
#include "exoservo/robotlink/protocol.hpp"

namespace exoservo::robotlink {

class MemoryChannel final : public Channel {
 public:
  static constexpr std::size_t kCapacity = 256;

  /// Two joined ends; first's address is 127.0.0.1:1, second's 127.0.0.1:2.
  static std::pair<std::unique_ptr<MemoryChannel>, std::unique_ptr<MemoryChannel>> pair();

  bool send(const Endpoint& to, const std::uint8_t* data, std::size_t size) noexcept override;
  std::size_t receive(std::uint8_t* buffer, std::size_t capacity, Endpoint& from) noexcept override;
  bool wait(double timeout_s) noexcept override;  ///< never blocks: one thread holds both ends

  Endpoint address() const noexcept { return self_; }
  std::size_t waiting() const noexcept { return count_; }

 private:
  struct Datagram {
    std::array<std::uint8_t, kMaxDatagram> bytes{};
    std::size_t size = 0;
    Endpoint from;
  };
  explicit MemoryChannel(Endpoint self) : self_(self) {}

  Endpoint self_;
  MemoryChannel* peer_ = nullptr;
  std::array<Datagram, kCapacity> inbox_{};
  std::size_t head_ = 0;
  std::size_t count_ = 0;
};

}  // namespace exoservo::robotlink
