// core::percentile and core::median against their definitions worked by hand, and against a full
// sort on random samples (nth_element must pick what sorting would).
#include "exoservo/core/statistics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace exoservo::core {
namespace {

TEST(Statistics, NearestRankPercentileAndMedianByHand) {
  const std::vector<double> ten{7, 3, 10, 1, 9, 2, 8, 4, 6, 5};
  EXPECT_EQ(percentile(ten, 0), 1);     // the smallest
  EXPECT_EQ(percentile(ten, 50), 5);    // ⌈5⌉-th
  EXPECT_EQ(percentile(ten, 90), 9);    // ⌈9⌉-th
  EXPECT_EQ(percentile(ten, 95), 10);   // ⌈9.5⌉-th
  EXPECT_EQ(percentile(ten, 100), 10);  // the largest
  EXPECT_EQ(median(ten), 5.5);          // (5 + 6) / 2
  EXPECT_EQ(median({3, 1, 2}), 2);
  EXPECT_EQ(median({2}), 2);
  EXPECT_EQ(percentile({}, 50), 0);
  EXPECT_EQ(median({}), 0);
}

TEST(Statistics, AgreeWithAFullSortOnRandomSamples) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> value(0.0, 3.0);
  for (std::size_t n = 1; n < 60; ++n) {
    std::vector<double> v(n);
    for (double& x : v) x = value(rng);
    std::vector<double> sorted = v;
    std::sort(sorted.begin(), sorted.end());
    for (const double p : {1.0, 25.0, 50.0, 75.0, 99.0, 99.9}) {
      // The definition itself: the smallest sample with at least p % of the samples at or below it.
      std::size_t i = 0;
      while (100.0 * static_cast<double>(i + 1) < p * static_cast<double>(n)) ++i;
      EXPECT_EQ(percentile(v, p), sorted[i]) << n << " " << p;
    }
    const double expected = n % 2 == 1 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
    EXPECT_EQ(median(v), expected) << n;
  }
}

}  // namespace
}  // namespace exoservo::core
