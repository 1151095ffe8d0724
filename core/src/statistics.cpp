#include "exoservo/core/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace exoservo::core {

double percentile(std::vector<double> values, double p) {
  if (values.empty()) {
    return 0.0;
  }
  const double n = static_cast<double>(values.size());
  const auto index = static_cast<std::size_t>(std::clamp(std::ceil(p / 100.0 * n), 1.0, n)) - 1;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(index), values.end());
  return values[index];
}

double median(std::vector<double> values) {
  const std::size_t n = values.size();
  if (n == 0) {
    return 0.0;
  }
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(n / 2);
  std::nth_element(values.begin(), middle, values.end());
  if (n % 2 == 1) {
    return *middle;
  }
  // The other middle sample: the largest of the lower half, which nth_element left below it.
  return 0.5 * (*std::max_element(values.begin(), middle) + *middle);
}

}  // namespace exoservo::core
