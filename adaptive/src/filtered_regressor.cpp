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

void FilteredRegressor::reset(const Vector3& x0) noexcept {
  phi_.setZero();
  x_ = x0;
  x_filtered_ = x0;
}

void FilteredRegressor::update(const Matrix35& Q, const Vector3& x) noexcept {
  // Exact discretization of ẏ = Λ (u − y) for u held over the tick.
  phi_ = a_ * phi_ + (1.0 - a_) * Q;
  x_filtered_ = a_ * x_filtered_ + (1.0 - a_) * x;
  x_ = x;
}

}  // namespace exoservo::adaptive
