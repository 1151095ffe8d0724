// The loop's mailbox: measurements cross in order and are never waited for; a full queue drops
// and counts; the prior channel always hands the reader the newest value, whole, across threads.
#include "exoservo/core/measurement_mailbox.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

namespace exoservo::core {
namespace {

PoseMeasurement numbered(std::uint64_t n) {
  PoseMeasurement m;
  m.sequence = n;
  m.t_capture = static_cast<double>(n);
  return m;
}

TEST(MeasurementMailbox, MeasurementsArriveInOrderAndAFullQueueDropsAndCounts) {
  MeasurementMailbox box;
  for (std::uint64_t n = 0; n < MeasurementMailbox::kCapacity; ++n) {
    ASSERT_TRUE(box.post(numbered(n)));
  }
  EXPECT_FALSE(box.post(numbered(99)));  // full: the camera side does not wait
  EXPECT_EQ(box.dropped(), 1u);
  PoseMeasurement m;
  for (std::uint64_t n = 0; n < MeasurementMailbox::kCapacity; ++n) {
    ASSERT_TRUE(box.take(m));
    EXPECT_EQ(m.sequence, n);
  }
  EXPECT_FALSE(box.take(m));
}

TEST(MeasurementMailbox, ThePriorIsTheNewestPublishedAndAbsentBeforeTheFirst) {
  MeasurementMailbox box;
  EXPECT_FALSE(box.prior().has_value());
  for (int k = 1; k <= 5; ++k) {
    PosePrior p;
    p.t = k;
    box.publish(p);
  }
  ASSERT_TRUE(box.prior().has_value());
  EXPECT_EQ(box.prior()->t, 5.0);
  EXPECT_EQ(box.prior()->t, 5.0);  // read again without a new one: still the newest
  box.publish({6.0, Isometry3::Identity()});
  EXPECT_EQ(box.prior()->t, 6.0);
}

// Two threads as in a live run: the loop publishes priors and takes measurements, the camera
// posts measurements and reads priors. Every measurement that was not counted as dropped arrives,
// in order; every prior read is whole (its time and its translation were written together) and
// never older than one read before.
TEST(MeasurementMailbox, TwoThreadsSeeWholeValuesInOrder) {
  MeasurementMailbox box;
  constexpr std::uint64_t kMeasurements = 20000;
  constexpr int kPriors = 200000;
  std::atomic<bool> loop_done{false};
  std::uint64_t received = 0;
  std::uint64_t out_of_order = 0;
  std::thread loop([&] {
    PoseMeasurement m;
    std::uint64_t expected = 0;
    for (int k = 1; k <= kPriors; ++k) {
      PosePrior p;
      p.t = k;
      p.T_cam_tool.translation() = Vector3::Constant(k);
      box.publish(p);
      while (box.take(m)) {
        out_of_order += m.sequence < expected ? 1 : 0;
        expected = m.sequence + 1;
        ++received;
      }
    }
    loop_done = true;
    while (box.take(m)) {
      ++received;
    }
  });
  std::uint64_t torn = 0;
  std::uint64_t backwards = 0;
  double last = 0.0;
  for (std::uint64_t n = 0; n < kMeasurements; ++n) {
    box.post(numbered(n));
    if (const auto p = box.prior()) {
      torn += p->T_cam_tool.translation() != Vector3::Constant(p->t) ? 1 : 0;
      backwards += p->t < last ? 1 : 0;
      last = p->t;
    }
  }
  loop.join();
  PoseMeasurement m;
  while (box.take(m)) {
    ++received;
  }
  EXPECT_TRUE(loop_done);
  EXPECT_EQ(received + box.dropped(), kMeasurements);
  EXPECT_EQ(out_of_order, 0u);
  EXPECT_EQ(torn, 0u);
  EXPECT_EQ(backwards, 0u);
}

}  // namespace
}  // namespace exoservo::core

// The tracker's prior rule (every tracker feeding a loop): the prediction while it is at most
// kMaxAge old on the loop's clock, none after, none without one.
TEST(Mailbox, APriorSteersTheTrackerOnlyWhileItIsFresh) {
  using exoservo::core::fresh_prior;
  using exoservo::core::PosePrior;
  PosePrior prior;
  prior.t = 0.0;  // so that the age at the bound is kMaxAge exactly, not kMaxAge rounded
  prior.T_cam_tool.translation() << 0.1, 0.2, 0.9;
  ASSERT_TRUE(fresh_prior(prior, 0.0).has_value());
  EXPECT_EQ(fresh_prior(prior, 0.0)->translation(), prior.T_cam_tool.translation());
  EXPECT_TRUE(fresh_prior(prior, PosePrior::kMaxAge).has_value());
  EXPECT_FALSE(fresh_prior(prior, PosePrior::kMaxAge + 1e-9).has_value());
  EXPECT_FALSE(fresh_prior(std::nullopt, 2.0).has_value());
}
