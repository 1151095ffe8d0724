// ReadAhead (replay/read_ahead.hpp), which the replay reads its rows, images and truth through:
// every value arrives once and in order however the two sides' speeds compare (the producer is
// woken only when the queue is down to half), a producer left waiting is stopped, and a producer's
// error reaches the consumer after what came before it.
#include "exoservo/replay/read_ahead.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <thread>

namespace exoservo::replay {
namespace {

// Counts 0..n−1 through a queue of `capacity`, the consumer sleeping every `consumer_every`-th
// value (a slow consumer: the producer waits on a full queue) or the producer every
// `producer_every`-th (a slow producer: the consumer waits on an empty one).
void count_through(std::size_t capacity, int n, int consumer_every, int producer_every) {
  ReadAhead<int> ahead(capacity, [n, producer_every](const ReadAhead<int>::Push& push) {
    for (int i = 0; i < n; ++i) {
      if (producer_every > 0 && i % producer_every == 0) {
        std::this_thread::sleep_for(std::chrono::microseconds(200));
      }
      if (!push(int(i))) {
        return;
      }
    }
  });
  int expected = 0;
  while (int* v = ahead.front()) {
    ASSERT_EQ(*v, expected) << "capacity " << capacity;
    ahead.pop();
    ++expected;
    if (consumer_every > 0 && expected % consumer_every == 0) {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  }
  EXPECT_EQ(expected, n) << "capacity " << capacity;
}

TEST(ReadAhead, EveryValueArrivesOnceInOrderWhicheverSideIsSlower) {
  for (std::size_t capacity : {1u, 2u, 3u, 4u, 64u}) {
    count_through(capacity, 2000, 0, 0);
    count_through(capacity, 300, 7, 0);  // the producer fills the queue and waits
    count_through(capacity, 300, 0, 7);  // the consumer empties it and waits
  }
}

TEST(ReadAhead, AProducerWaitingOnAFullQueueIsStoppedWhenTheConsumerGoes) {
  bool returned = false;
  {
    ReadAhead<int> ahead(2, [&returned](const ReadAhead<int>::Push& push) {
      for (int i = 0;; ++i) {
        if (!push(int(i))) {
          returned = true;
          return;
        }
      }
    });
    ASSERT_NE(ahead.front(), nullptr);
    EXPECT_EQ(*ahead.front(), 0);
  }  // joins the producer: this returns only once push() has said false
  EXPECT_TRUE(returned);
}

TEST(ReadAhead, AProducersErrorReachesTheConsumerAfterWhatCameBeforeIt) {
  ReadAhead<int> ahead(4, [](const ReadAhead<int>::Push& push) {
    push(1);
    push(2);
    throw std::runtime_error("joints/data.csv line 3: bad row");
  });
  for (int expected : {1, 2}) {
    int* v = ahead.front();
    ASSERT_NE(v, nullptr);
    EXPECT_EQ(*v, expected);
    ahead.pop();
  }
  try {
    ahead.front();
    FAIL() << "the producer's error was not passed on";
  } catch (const DatasetError& e) {
    EXPECT_STREQ(e.what(), "joints/data.csv line 3: bad row");
  }
}

}  // namespace
}  // namespace exoservo::replay
