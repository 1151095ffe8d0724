// A Channel that misbehaves on purpose, for the fault matrix (`exoservo faults`): it wraps the
// sending side of another channel and loses, bursts, delays, duplicates, reorders or corrupts
// what is sent through it, or cuts it off, on a schedule in the loop's (virtual) time. Seeded:
// the same faults every run. Real-time safe (fixed storage).
#pragma once

#include <array>
#include <cstdint>
#include <random>

#include "exoservo/core/clock.hpp"
#include "exoservo/robotlink/channel.hpp"
#include "exoservo/robotlink/protocol.hpp"

namespace exoservo::robotlink {

struct LinkFaults {
  double loss = 0.0;         ///< probability each datagram is lost
  double burst_start = -1.0; ///< s: from the first datagram sent at or after it ...
  int burst_length = 0;      ///< ... this many in a row are lost
  double delay = 0.0;        ///< s every datagram sent in [delay_start, delay_end) is held back
  double delay_start = -1.0;
  double delay_end = -1.0;
  double duplicate = 0.0;    ///< probability a datagram is sent twice
  double reorder = 0.0;      ///< probability a datagram is held back and sent after the next one
  double corrupt = 0.0;      ///< probability one random bit of a datagram is flipped
  double cut_at = -1.0;      ///< s from which nothing passes (the sender is gone); < 0: never
};

/// What the faults did.
struct FaultCounts {
  std::uint64_t sent = 0, lost = 0, delayed = 0, duplicated = 0, reordered = 0, corrupted = 0, cut = 0;
};

class FaultyChannel final : public Channel {
 public:
  FaultyChannel(Channel& inner, const core::Clock& clock, LinkFaults faults, std::uint64_t seed);

  bool send(const Endpoint& to, const std::uint8_t* data, std::size_t size) noexcept override;
  /// Releases what is due, then receives from the wrapped channel (faults act on sending only).
  std::size_t receive(std::uint8_t* buffer, std::size_t capacity, Endpoint& from) noexcept override;
  bool wait(double timeout_s) noexcept override { return inner_.wait(timeout_s); }

  const FaultCounts& counts() const noexcept { return counts_; }

 private:
  struct Held {
    std::array<std::uint8_t, kMaxDatagram> bytes{};
    std::size_t size = 0;
    Endpoint to;
    double release = 0.0;
  };
  static constexpr std::size_t kHeld = 512;
  bool chance(double p) noexcept { return p > 0.0 && uniform_(rng_) < p; }
  void hold(const Endpoint& to, const std::uint8_t* data, std::size_t size, double release) noexcept;
  void release_due() noexcept;

  Channel& inner_;
  const core::Clock& clock_;
  LinkFaults faults_;
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  FaultCounts counts_;
  int burst_left_ = -1;  // −1: the burst has not begun
  std::array<Held, kHeld> held_{};
  std::size_t held_count_ = 0;
  bool holding_for_reorder_ = false;
  Held reorder_slot_;
};

}  // namespace exoservo::robotlink
