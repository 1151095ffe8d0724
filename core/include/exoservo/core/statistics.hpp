// The order statistics every figure is quoted with, defined once: the nearest-rank percentile
// (the value below which p % of the samples fall, itself a sample) and the median (the middle
// sample, or the mean of the two middle ones).
#pragma once

#include <vector>

namespace exoservo::core {

/// The nearest-rank p-th percentile, p in [0, 100]: the ⌈p·n/100⌉-th smallest sample (the
/// smallest for p = 0, the largest for p = 100); 0 for no samples.
double percentile(std::vector<double> values, double p);

/// The median: the middle sample of an odd count, the mean of the two middle ones of an even
/// count; 0 for no samples.
double median(std::vector<double> values);

}  // namespace exoservo::core
