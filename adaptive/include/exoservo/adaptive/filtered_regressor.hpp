// The filter (d/dt + Λ) z = Λ ẋ and the filtered kinematic regressor φ (Brahmi et al. 2018,
// eqs. 6–8): z = Λ/(s + Λ) ẋ = φ γ_k with φ = Λ/(s + Λ) Q. Neither velocity is differentiated:
// with x = x_fixed + W(q) γ_k and Q = dW/dt (kinematics/regressor.hpp), z = Λ (x − x_f) and
// φ = Λ (W − W_f), where y_f = Λ/(s + Λ) y. Discretized exactly for inputs held over each tick
// (zero-order hold): y_f ← a y_f + (1 − a) y, a = exp(−Λ dt); the same recursion on x and on W
// keeps z − φ γ_k = Λ (r − r_f), r = x − W γ_k, exactly, so for the true γ_k and a constant x_fixed
// the prediction error decays to zero whatever the inputs. That is why the loop feeds it the last
// camera measurement and the joints at its capture, held between frames, rather than the fused
// estimate: the fused estimate moves with γ̂ between frames, so z would partly be φ γ̂ itself.
// Starts with z(0) = 0, φ(0) = 0. Real-time safe.
#pragma once

#include "exoservo/kinematics/regressor.hpp"

namespace exoservo::adaptive {

using core::Vector3;
using kinematics::Matrix35;
using kinematics::Vector5;

class FilteredRegressor {
 public:
  /// lambda: Λ, 1/s (> 0); dt: tick, s.
  FilteredRegressor(double lambda, double dt);

  /// Starts the filters at rest at the position x0 with the position regressor W0 (z = 0, φ = 0).
  void reset(const Matrix35& W0, const Vector3& x0) noexcept;
  /// One tick with the position regressor W(q) and the measured position x (same frame).
  void update(const Matrix35& W, const Vector3& x) noexcept;

  Matrix35 phi() const noexcept { return lambda_ * (W_ - W_filtered_); }
  Vector3 z() const noexcept { return lambda_ * (x_ - x_filtered_); }
  double lambda() const noexcept { return lambda_; }

 private:
  double lambda_;
  double a_;  // exp(−Λ dt)
  Matrix35 W_ = Matrix35::Zero();
  Matrix35 W_filtered_ = Matrix35::Zero();
  Vector3 x_ = Vector3::Zero();
  Vector3 x_filtered_ = Vector3::Zero();
};

}  // namespace exoservo::adaptive
