// The filter (d/dt + Λ) z = Λ ẋ and the filtered kinematic regressor φ (Brahmi et al. 2018,
// eqs. 6–8): z = Λ/(s + Λ) ẋ = φ γ_k with φ = Λ/(s + Λ) Q. The velocity is never
// differentiated: z = Λ (x − x_f) with x_f = Λ/(s + Λ) x. Discretized exactly for a signal held
// over each tick (zero-order hold): y ← a y + (1 − a) u, a = exp(−Λ dt). Starts with z(0) = 0,
// φ(0) = 0 (the robot starts at rest). Real-time safe.
#pragma once

#include "exoservo/kinematics/regressor.hpp"

namespace exoservo::adaptive {

using kinematics::Matrix35;
using kinematics::Vector5;
using core::Vector3;

class FilteredRegressor {
 public:
  /// lambda: Λ, 1/s (> 0); dt: tick, s.
  FilteredRegressor(double lambda, double dt);

  /// Starts the filters at the position x0 (z = 0, φ = 0).
  void reset(const Vector3& x0) noexcept;
  /// One tick with the regressor Q(q, q̇) and the (estimated) position x of this tick.
  void update(const Matrix35& Q, const Vector3& x) noexcept;

  const Matrix35& phi() const noexcept { return phi_; }
  Vector3 z() const noexcept { return lambda_ * (x_ - x_filtered_); }
  double lambda() const noexcept { return lambda_; }

 private:
  double lambda_;
  double a_;  // exp(−Λ dt)
  Matrix35 phi_ = Matrix35::Zero();
  Vector3 x_ = Vector3::Zero();
  Vector3 x_filtered_ = Vector3::Zero();
};

}  // namespace exoservo::adaptive
