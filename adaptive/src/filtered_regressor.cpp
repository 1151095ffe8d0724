#include "exoservo/adaptive/filtered_regressor.hpp"

#include <cmath>
#include <string>

#include "exoservo/core/error.hpp"

namespace exoservo::adaptive {

FilteredRegressor::FilteredRegressor(double lambda, double dt) : lambda_(lambda), a_(std::exp(-lambda * dt)) {
  if (!(lambda > 0.0) || !(dt > 0.0)) {
    throw InputError("filtered regressor: Λ and dt must be positive (Λ = " + std::to_string(lambda) + ")");
  }
}

void FilteredRegressor::reset(const Matrix35& W0, const Vector3& x0) noexcept {
  W_ = W0;
  W_filtered_ = W0;
  x_ = x0;
  x_filtered_ = x0;
}

void FilteredRegressor::update(const Matrix35& W, const Vector3& x) noexcept {
  // Exact discretization of ẏ_f = Λ (y − y_f) for y held over the tick.
  W_filtered_ = a_ * W_filtered_ + (1.0 - a_) * W;
  x_filtered_ = a_ * x_filtered_ + (1.0 - a_) * x;
  W_ = W;
  x_ = x;
}

}  // namespace exoservo::adaptive
