// The dataset writer's producer side, which the control tick calls, allocates nothing once its
// image slots are sized (checked with the counting malloc of this binary).
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "alloc_counter.hpp"
#include "exoservo/datasets/writer.hpp"

namespace exoservo::datasets {
namespace {

// The producers' side is what the control tick calls: once the image slots have held a frame of
// this size, no call allocates (the rings and slots are preallocated).
TEST(Dataset, TheProducersSideAllocatesNothing) {
  if (!exoservo::testing::allocation_counting_available()) {
    GTEST_SKIP() << "allocation counting is unavailable in sanitizer builds";
  }
  const std::string dir = ::testing::TempDir() + "/dataset_alloc_" + std::to_string(getpid());
  std::filesystem::remove_all(dir);
  DatasetMeta meta;
  meta.exoservo_version = "test";
  meta.created_utc = "2026-12-15T07:00:00Z";
  meta.producer = "run";
  WriterConfig config;
  config.truth = true;
  config.images = true;
  vision::Image im;
  im.width = 64;
  im.height = 48;
  im.channels = 1;
  im.data.assign(64 * 48, 128);
  DatasetWriter w(dir, meta, config);
  for (std::size_t k = 0; k < 8; ++k) {  // every slot once, and wait until each is free again
    w.frame(to_ns(0.033 * static_cast<double>(k)), k, im);
  }
  for (int i = 0; i < 500 && w.stats().images < 8; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const JointRow j;
  const MeasurementRow m;
  const EventRow e = make_event(5, "phase", "exercising");
  EstimateRow est;
  TruthRow t;
  exoservo::testing::AllocationGuard guard;
  for (int k = 0; k < 100; ++k) {
    w.joints(j);
    w.estimate(est);
    w.truth(t);
    w.event(e);
    w.measurement(m);
  }
  w.frame(to_ns(1.0), 9, im);
  EXPECT_EQ(guard.count(), 0);
  w.close();
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace exoservo::datasets
