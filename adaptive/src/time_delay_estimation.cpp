#include "exoservo/adaptive/time_delay_estimation.hpp"

#include <cmath>

#include "exoservo/core/error.hpp"

namespace exoservo::adaptive {

TimeDelayEstimator::TimeDelayEstimator(double dt, double cutoff_hz)
    : a_(std::exp(-2.0 * core::kPi * cutoff_hz * dt)) {
  if (!(dt > 0.0) || !(cutoff_hz > 0.0)) {
    throw InputError("time delay estimation: dt and the filter cutoff must be positive");
  }
}

RecursiveErrorEstimator::RecursiveErrorEstimator(double k4, double forgetting_time, double dt)
    : k4_(k4), rho_(forgetting_time > 0.0 ? std::exp(-dt / forgetting_time) : 1.0) {
  if (!(k4 >= 0.0) || !(forgetting_time >= 0.0) || !(dt > 0.0)) {
    throw InputError("recursive estimator: k4 and the forgetting time must not be negative, dt must be positive");
  }
}

void TimeDelayEstimator::reset() noexcept {
  first_ = true;
  ddq_filtered_.setZero();
  known_filtered_.setZero();
  H_hat_.setZero();
}

const Vector7& TimeDelayEstimator::update(const Vector7& ddq, const Vector7& f_previous,
                                          const Vector7& U_applied) noexcept {
  if (first_) {
    first_ = false;
    return H_hat_;  // Ĥ = 0 until one tick of history exists
  }
  ddq_filtered_ = a_ * ddq_filtered_ + (1.0 - a_) * ddq;
  known_filtered_ = a_ * known_filtered_ + (1.0 - a_) * (f_previous + U_applied);
  H_hat_ = ddq_filtered_ - known_filtered_;  // eq. (24)
  return H_hat_;
}

}  // namespace exoservo::adaptive
